#pragma once

#include <Eigen/Core>

namespace lookout {

// A printed calibration chessboard as the simulator draws it: (cols + 1) x (rows + 1) squares,
// so cols x rows inner corners (the count cv::findChessboardCorners is given), inside a white
// margin that lets the detector see the outer squares as quads.
//
// On the board, points are metres along its right and up axes from its centre (PlacedBoard).
// Object points follow OpenCV's convention: inner corner (col, row) is (col, row, 0) * square_m,
// index row * cols + col, col growing along the board's right axis and row down it (against
// up), so corner 0 is the upper-left one seen from the front.
struct ChessboardPattern {
  int cols = 9;            // inner corners per row
  int rows = 6;            // inner corners per column
  double square_m = 0.09;  // side of one square
  double margin_m = 0.09;  // white border beyond the outer squares

  // Half the board's width and height, margin included.
  Eigen::Vector2d HalfExtentM() const;
  // Inner corner (col, row) on the board (metres along right and up from the centre).
  Eigen::Vector2d CornerOnBoard(int col, int row) const;
  // Albedo (linear RGB) at a board point: squares alternate, the upper-left one black; the
  // margin is white.
  Eigen::Vector3f Albedo(const Eigen::Vector2d& on_board_m) const;
  // Which square (or which part of the margin) holds a board point, as one number; each value
  // is a convex region, so a pixel whose four corners agree has no edge inside.
  int Region(const Eigen::Vector2d& on_board_m) const;
  // Throws lookout::Error naming the bad field.
  void Check() const;
};

}  // namespace lookout
