#include "core/sim/chessboard.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>

namespace lookout {
namespace {

// Same printed black and white as the hull markers' checker (CheckerAlbedo).
const Eigen::Vector3f kWhite(0.9f, 0.9f, 0.88f);
const Eigen::Vector3f kBlack(0.03f, 0.03f, 0.035f);

// Square column and row of a board point, -1 or cols + 1 (rows + 1) in the margin.
Eigen::Vector2i SquareOf(const ChessboardPattern& b, const Eigen::Vector2d& p) {
  const int i = static_cast<int>(std::floor(p.x() / b.square_m + 0.5 * (b.cols + 1)));
  const int j = static_cast<int>(std::floor(0.5 * (b.rows + 1) - p.y() / b.square_m));
  return {std::clamp(i, -1, b.cols + 1), std::clamp(j, -1, b.rows + 1)};
}

}  // namespace

Eigen::Vector2d ChessboardPattern::HalfExtentM() const {
  return {0.5 * (cols + 1) * square_m + margin_m, 0.5 * (rows + 1) * square_m + margin_m};
}

Eigen::Vector2d ChessboardPattern::CornerOnBoard(int col, int row) const {
  return {(col - 0.5 * (cols - 1)) * square_m, (0.5 * (rows - 1) - row) * square_m};
}

Eigen::Vector3f ChessboardPattern::Albedo(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i s = SquareOf(*this, p);
  const bool in_squares = s.x() >= 0 && s.x() <= cols && s.y() >= 0 && s.y() <= rows;
  return in_squares && (s.x() + s.y()) % 2 == 0 ? kBlack : kWhite;
}

int ChessboardPattern::Region(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i s = SquareOf(*this, p);
  return (s.x() + 1) + (s.y() + 1) * (cols + 3);
}

void ChessboardPattern::Check() const {
  LOOKOUT_CHECK(cols >= 2 && rows >= 2 && cols <= 50 && rows <= 50)
      << "board: cols and rows (inner corners) must be in [2, 50], got " << cols << "x" << rows;
  LOOKOUT_CHECK(cols != rows) << "board: cols and rows must differ (" << cols << "x" << rows
                              << "), or the detector cannot tell the board's orientation";
  LOOKOUT_CHECK(square_m > 0.0 && square_m <= 1.0)
      << "board: square_m must be in (0, 1] m, got " << square_m;
  LOOKOUT_CHECK(margin_m >= 0.0 && margin_m <= 10.0 * square_m)
      << "board: margin_m must be in [0, 10 squares], got " << margin_m;
}

}  // namespace lookout
