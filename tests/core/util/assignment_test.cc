// The Hungarian method against hand-solved matrices and against brute force.
#include "core/util/assignment.h"

#include "core/util/check.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lookout {
namespace {

using ::testing::ElementsAre;

constexpr double kInf = std::numeric_limits<double>::infinity();

double Total(const Eigen::MatrixXd& cost, const std::vector<int>& col_of_row) {
  double sum = 0.0;
  for (size_t r = 0; r < col_of_row.size(); ++r) {
    if (col_of_row[r] >= 0) sum += cost(r, col_of_row[r]);
  }
  return sum;
}

// Least total over every way of giving min(rows, cols) rows distinct columns.
double BruteForce(const Eigen::MatrixXd& cost) {
  const bool transpose = cost.rows() > cost.cols();
  const Eigen::MatrixXd c = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;
  std::vector<int> cols(c.cols());
  std::iota(cols.begin(), cols.end(), 0);
  double best = kInf;
  do {
    double sum = 0.0;
    for (Eigen::Index r = 0; r < c.rows(); ++r) sum += c(r, cols[r]);
    best = std::min(best, sum);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(MinCostAssignment, HandSolvedThreeByThreeWhereGreedyFails) {
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3,  //
      2, 0, 5,      //
      3, 2, 2;
  // Greedy takes the 0 (row 1, col 1) first and ends at 0 + 3 + 3 = 6; the optimum is
  // 1 + 2 + 2 = 5 (row 0 -> 1, row 1 -> 0, row 2 -> 2), the only assignment of total 5.
  const std::vector<int> a = MinCostAssignment(cost);
  EXPECT_THAT(a, ElementsAre(1, 0, 2));
  EXPECT_DOUBLE_EQ(Total(cost, a), 5.0);
}

TEST(MinCostAssignment, RectangularBothWays) {
  Eigen::MatrixXd wide(2, 3);
  wide << 7, 3, 9,  //
      2, 8, 6;
  EXPECT_THAT(MinCostAssignment(wide), ElementsAre(1, 0));  // 3 + 2
  // Three rows, two columns: the row left over gets -1 (rows 0 and 1 at 2 + 3).
  const std::vector<int> tall = MinCostAssignment(Eigen::MatrixXd(wide.transpose()));
  EXPECT_THAT(tall, ElementsAre(1, 0, -1));
  EXPECT_TRUE(MinCostAssignment(Eigen::MatrixXd(0, 4)).empty());
  EXPECT_THAT(MinCostAssignment(Eigen::MatrixXd(2, 0)), ElementsAre(-1, -1));
}

TEST(MinCostAssignment, NegativeCostsMaximise) {
  Eigen::MatrixXd gain(2, 2);
  gain << 5, 4,  //
      3, 1;
  // Maximum 4 + 3 = 7 (not 5 + 1 = 6).
  EXPECT_THAT(MinCostAssignment(-gain), ElementsAre(1, 0));
}

TEST(MinCostAssignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> uniform(0.0, 100.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 6, cols = 1 + (trial / 6) % 6;
    Eigen::MatrixXd cost(rows, cols);
    for (Eigen::Index k = 0; k < cost.size(); ++k) {
      // Integers in half the trials, so that ties occur.
      cost.data()[k] = trial % 2 ? uniform(rng) : std::floor(uniform(rng) / 20.0);
    }
    const std::vector<int> a = MinCostAssignment(cost);
    ASSERT_EQ(a.size(), static_cast<size_t>(rows));
    std::vector<int> used;
    for (int c : a) {
      if (c >= 0) used.push_back(c);
    }
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "column used twice";
    EXPECT_EQ(used.size(), static_cast<size_t>(std::min(rows, cols)));
    EXPECT_NEAR(Total(cost, a), BruteForce(cost), 1e-9) << rows << "x" << cols;
  }
}

TEST(MinCostAssignment, RejectsInfiniteCosts) {
  Eigen::MatrixXd cost(1, 1);
  cost << kInf;
  EXPECT_THROW(MinCostAssignment(cost), Error);
}

TEST(GatedMinCostAssignment, PairsTheMostThenTheLeastCost) {
  // A-1 alone costs 1, but A-2 with B-1 pairs both (10 + 2): more pairs first.
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 10,  //
      2, kInf;
  EXPECT_THAT(GatedMinCostAssignment(cost), ElementsAre(1, 0));
  // Nothing allowed for B: A takes the cheaper one.
  cost << 1, 0.5,  //
      kInf, std::nan("");
  EXPECT_THAT(GatedMinCostAssignment(cost), ElementsAre(1, -1));
  cost.setConstant(kInf);
  EXPECT_THAT(GatedMinCostAssignment(cost), ElementsAre(-1, -1));
}

TEST(GatedMinCostAssignment, NegativeAllowedCosts) {
  Eigen::MatrixXd cost(2, 3);
  cost << -5, kInf, -1,  //
      -4, -3, kInf;
  // Two pairs either way: -5 + -3 = -8 beats -1 + -4 = -5.
  EXPECT_THAT(GatedMinCostAssignment(cost), ElementsAre(0, 1));
}

}  // namespace
}  // namespace lookout
