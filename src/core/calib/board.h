#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

// A calibration board: a chessboard (cols x rows inner corners) or a ChArUco board (cols x
// rows squares, markers from an OpenCV dictionary).
struct BoardSpec {
  enum class Kind { kChessboard, kCharuco };
  Kind kind = Kind::kChessboard;
  int cols = 9;  // chessboard: inner corners per row; ChArUco: squares per row
  int rows = 6;
  double square_m = 0.025;
  double marker_m = 0.0;                    // ChArUco marker side (0: 0.7 of the square)
  std::string dictionary = "DICT_5X5_100";  // ChArUco: cv::aruco predefined dictionary name
  void Check() const;
  // "9x6" (or "charuco:5x7") -> cols, rows; throws lookout::Error naming the text.
  static BoardSpec Parse(const std::string& text, double square_m);
  std::string ToString() const;
  // The board's corner positions on its plane (z = 0), index order of the detections.
  std::vector<cv::Point3f> ObjectPoints() const;
};

// The board found in one image.
struct BoardView {
  std::string label;  // file name or "frame 12"
  bool found = false;
  std::string reason;                // why not found, or why rejected
  std::vector<cv::Point2f> corners;  // sub-pixel image corners
  std::vector<int> ids;              // index into BoardSpec::ObjectPoints() per corner
  // Filled by the calibration:
  double rms_px = 0.0;
  bool rejected = false;
};

struct BoardDetectionOptions {
  int subpix_window_px = 0;  // cornerSubPix half window; 0: from the square size in the image
  bool fast_check = false;   // CALIB_CB_FAST_CHECK, for live preview
};

// Finds the board (cv::findChessboardCorners + cornerSubPix, or the ChArUco markers and
// interpolated corners). A view that is not found carries the reason.
BoardView DetectBoard(const cv::Mat& image, const BoardSpec& board,
                      const BoardDetectionOptions& options = {}, const std::string& label = "");

// Where corners have been seen: a grid of `cells_x` x `cells_y` counts over the image.
cv::Mat1i CornerCoverage(const std::vector<BoardView>& views, cv::Size image_size, int cells_x,
                         int cells_y);
// Share of cells with at least one corner.
double CoverageShare(const cv::Mat1i& coverage);

}  // namespace lookout
