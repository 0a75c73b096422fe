#include "core/util/assignment.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout {
namespace {

// rows <= cols. Potentials u (rows) and v (cols) keep cost - u - v >= 0 with equality on the
// matching; each row in turn is added by a Dijkstra-like search for the shortest augmenting
// path in reduced costs (index 0 is a virtual column that holds the row being added).
std::vector<int> AssignRowsToColumns(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, 0);  // 1-based row matched to each column; 0: none
  std::vector<int> previous(m + 1, 0);    // the column before this one on the path
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int col = 0;
    std::vector<double> min_reduced(m + 1, kInf);
    std::vector<bool> used(m + 1, false);
    do {
      used[col] = true;
      const int row = row_of_col[col];
      double delta = kInf;
      int next = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = cost(row - 1, j - 1) - u[row] - v[j];
        if (reduced < min_reduced[j]) {
          min_reduced[j] = reduced;
          previous[j] = col;
        }
        if (min_reduced[j] < delta) {
          delta = min_reduced[j];
          next = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_reduced[j] -= delta;
        }
      }
      col = next;
    } while (row_of_col[col] != 0);
    // Flip the matching along the path back to the virtual column.
    do {
      const int before = previous[col];
      row_of_col[col] = row_of_col[before];
      col = before;
    } while (col != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (row_of_col[j] > 0) col_of_row[row_of_col[j] - 1] = j - 1;
  }
  return col_of_row;
}

}  // namespace

std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost) {
  LOOKOUT_CHECK(cost.allFinite()) << "assignment: every cost must be finite";
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  if (cost.rows() <= cost.cols()) return AssignRowsToColumns(cost);
  const std::vector<int> row_of_col = AssignRowsToColumns(cost.transpose());
  std::vector<int> col_of_row(cost.rows(), -1);
  for (size_t j = 0; j < row_of_col.size(); ++j) col_of_row[row_of_col[j]] = static_cast<int>(j);
  return col_of_row;
}

std::vector<int> GatedMinCostAssignment(const Eigen::MatrixXd& cost) {
  // Shifted to be >= 0, a forbidden pair costs more than all allowed ones together: one
  // more allowed pair then always lowers the total, and among assignments with as many
  // allowed pairs the shift adds the same to each, so the least cost wins as before.
  double lowest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < cost.size(); ++i) {
    if (std::isfinite(cost.data()[i])) lowest = std::min(lowest, cost.data()[i]);
  }
  if (!std::isfinite(lowest)) return std::vector<int>(cost.rows(), -1);  // nothing allowed
  Eigen::MatrixXd shifted(cost.rows(), cost.cols());
  double allowed_sum = 0.0;
  for (Eigen::Index i = 0; i < cost.size(); ++i) {
    if (std::isfinite(cost.data()[i])) allowed_sum += cost.data()[i] - lowest;
  }
  const double forbidden = allowed_sum + 1.0;
  for (Eigen::Index r = 0; r < cost.rows(); ++r) {
    for (Eigen::Index c = 0; c < cost.cols(); ++c) {
      shifted(r, c) = std::isfinite(cost(r, c)) ? cost(r, c) - lowest : forbidden;
    }
  }
  std::vector<int> col_of_row = MinCostAssignment(shifted);
  for (size_t r = 0; r < col_of_row.size(); ++r) {
    if (col_of_row[r] >= 0 && !std::isfinite(cost(r, col_of_row[r]))) col_of_row[r] = -1;
  }
  return col_of_row;
}

}  // namespace lookout
