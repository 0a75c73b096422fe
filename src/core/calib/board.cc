#include "core/calib/board.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

const std::map<std::string, int>& Dictionaries() {
  static const std::map<std::string, int> names = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  return names;
}

cv::Ptr<cv::aruco::CharucoBoard> MakeCharuco(const BoardSpec& b) {
  const double marker = b.marker_m > 0 ? b.marker_m : 0.7 * b.square_m;
  return cv::aruco::CharucoBoard::create(
      b.cols, b.rows, static_cast<float>(b.square_m), static_cast<float>(marker),
      cv::aruco::getPredefinedDictionary(Dictionaries().at(b.dictionary)));
}

cv::Mat Gray(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    gray = image;
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U, gray.depth() == CV_16U ? 1.0 / 256 : 1.0);
  return gray;
}

// Half window for cornerSubPix: a third of the smallest spacing between neighbouring corners,
// so the window never reaches the next corner, and at least 2 px.
int SubPixWindow(const std::vector<cv::Point2f>& corners, int cols) {
  double spacing = 1e9;
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    if ((i + 1) % cols == 0) continue;
    spacing = std::min(spacing, cv::norm(corners[i + 1] - corners[i]));
  }
  return std::clamp(static_cast<int>(spacing / 3), 2, 11);
}

}  // namespace

void BoardSpec::Check() const {
  LOOKOUT_CHECK(cols >= 2 && rows >= 2)
      << "board: " << cols << "x" << rows << " is too small (at least 2x2 corners)";
  LOOKOUT_CHECK(cols <= 100 && rows <= 100) << "board: " << cols << "x" << rows << " is too large";
  LOOKOUT_CHECK(square_m > 0 && std::isfinite(square_m))
      << "square_m: the board's square must be a positive size, got " << square_m;
  if (kind == Kind::kCharuco) {
    LOOKOUT_CHECK(cols >= 3 && rows >= 3) << "board: a ChArUco board needs at least 3x3 squares";
    LOOKOUT_CHECK(Dictionaries().count(dictionary))
        << "board: unknown ArUco dictionary '" << dictionary << "'";
    LOOKOUT_CHECK(marker_m >= 0 && marker_m < square_m)
        << "marker_m: the marker must be smaller than the square";
  }
}

BoardSpec BoardSpec::Parse(const std::string& text, double square_m) {
  BoardSpec b;
  std::string dims = text;
  if (dims.rfind("charuco:", 0) == 0) {
    b.kind = Kind::kCharuco;
    dims = dims.substr(8);
  } else if (dims.rfind("chessboard:", 0) == 0) {
    dims = dims.substr(11);
  }
  const size_t x = dims.find('x');
  char* end1 = nullptr;
  char* end2 = nullptr;
  if (x != std::string::npos) {
    b.cols = static_cast<int>(std::strtol(dims.c_str(), &end1, 10));
    b.rows = static_cast<int>(std::strtol(dims.c_str() + x + 1, &end2, 10));
  }
  if (x == std::string::npos || end1 != dims.c_str() + x || *end2 != '\0') {
    throw Error("board '" + text +
                "': expected COLSxROWS inner corners (e.g. 9x6), or "
                "charuco:COLSxROWS squares");
  }
  b.square_m = square_m;
  b.Check();
  return b;
}

std::string BoardSpec::ToString() const {
  return std::string(kind == Kind::kCharuco ? "charuco:" : "") + std::to_string(cols) + "x" +
         std::to_string(rows);
}

std::vector<cv::Point3f> BoardSpec::ObjectPoints() const {
  if (kind == Kind::kCharuco) return MakeCharuco(*this)->chessboardCorners;
  std::vector<cv::Point3f> points;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      points.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m), 0.f);
    }
  }
  return points;
}

BoardView DetectBoard(const cv::Mat& image, const BoardSpec& board,
                      const BoardDetectionOptions& options, const std::string& label) {
  board.Check();
  BoardView view;
  view.label = label;
  if (image.empty()) {
    view.reason = "empty image";
    return view;
  }
  const cv::Mat gray = Gray(image);
  if (board.kind == BoardSpec::Kind::kChessboard) {
    int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
    if (options.fast_check) flags |= cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(gray, cv::Size(board.cols, board.rows), view.corners, flags)) {
      view.corners.clear();
      view.reason = "no " + board.ToString() + " chessboard found";
      return view;
    }
    const int w = options.subpix_window_px > 0 ? options.subpix_window_px
                                               : SubPixWindow(view.corners, board.cols);
    cv::cornerSubPix(gray, view.corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
    for (int i = 0; i < static_cast<int>(view.corners.size()); ++i) view.ids.push_back(i);
  } else {
    const cv::Ptr<cv::aruco::CharucoBoard> charuco = MakeCharuco(board);
    std::vector<std::vector<cv::Point2f>> marker_corners;
    std::vector<int> marker_ids;
    cv::aruco::detectMarkers(gray, charuco->dictionary, marker_corners, marker_ids);
    if (marker_ids.empty()) {
      view.reason = "no ArUco markers of " + board.dictionary + " found";
      return view;
    }
    cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, charuco, view.corners,
                                         view.ids);
    if (view.corners.size() < 6) {
      view.reason = std::to_string(view.corners.size()) + " ChArUco corners found (6 needed)";
      view.corners.clear();
      view.ids.clear();
      return view;
    }
    // The interpolation puts corners where the markers' homography says (0.5 px off in
    // perspective); refine them on the checker like a chessboard's, with a window that stays
    // inside the white margin around the markers (0.15 of a square for 0.7 markers).
    double spacing = 1e9;
    for (size_t i = 0; i < view.corners.size(); ++i)
      for (size_t j = i + 1; j < view.corners.size(); ++j)
        spacing = std::min(spacing, cv::norm(view.corners[i] - view.corners[j]));
    const int w = options.subpix_window_px > 0
                      ? options.subpix_window_px
                      : std::clamp(static_cast<int>(0.12 * spacing), 2, 11);
    cv::cornerSubPix(gray, view.corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  }
  view.found = true;
  return view;
}

cv::Mat1i CornerCoverage(const std::vector<BoardView>& views, cv::Size image_size, int cells_x,
                         int cells_y) {
  LOOKOUT_CHECK(cells_x > 0 && cells_y > 0 && image_size.area() > 0) << "coverage: bad grid";
  cv::Mat1i counts(cells_y, cells_x, 0);
  for (const BoardView& v : views) {
    if (!v.found || v.rejected) continue;
    for (const cv::Point2f& p : v.corners) {
      const int cx = std::clamp(static_cast<int>(p.x * cells_x / image_size.width), 0, cells_x - 1);
      const int cy =
          std::clamp(static_cast<int>(p.y * cells_y / image_size.height), 0, cells_y - 1);
      ++counts(cy, cx);
    }
  }
  return counts;
}

double CoverageShare(const cv::Mat1i& coverage) {
  if (coverage.empty()) return 0.0;
  return static_cast<double>(cv::countNonZero(coverage)) / coverage.total();
}

}  // namespace lookout
