// Board calibration on OpenCV's own stereo samples (../shared/data/opencv-stereo-chessboard),
// beside OpenCV's calibrateCamera / stereoCalibrate run the usual way in the same test; and on
// a synthetic ChArUco board.
#include "core/calib/board_calibration.h"

#include "core/util/check.h"

#include <filesystem>

#include "../shared_data.h"
#include <gtest/gtest.h>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

namespace fs = std::filesystem;

using testing::SharedData;

std::vector<cv::Mat> LoadSide(const std::string& dir, const std::string& side) {
  std::vector<cv::Mat> images;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char name[32];
    std::snprintf(name, sizeof name, "%s%02d.jpg", side.c_str(), i);
    images.push_back(cv::imread(dir + "/" + name, cv::IMREAD_GRAYSCALE));
  }
  return images;
}

// OpenCV's documented procedure (samples/cpp/calibration.cpp): 11x11 cornerSubPix, flags 0.
double OpenCVMonoRms(const std::vector<cv::Mat>& images, double* fx) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<cv::Point3f> board;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 9; ++c) board.emplace_back(c * 0.025f, r * 0.025f, 0.f);
  for (const cv::Mat& im : images) {
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(im, {9, 6}, found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
      continue;
    cv::cornerSubPix(im, found, {11, 11}, {-1, -1},
                     {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01});
    corners.push_back(found);
    object.push_back(board);
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rv, tv;
  const double rms = cv::calibrateCamera(object, corners, images[0].size(), k, d, rv, tv, 0);
  *fx = k.at<double>(0, 0);
  return rms;
}

class OpenCVStereoChessboard : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = SharedData("opencv-stereo-chessboard");
    if (dir_.empty()) GTEST_SKIP() << "opencv-stereo-chessboard not found";
    board_ = BoardSpec::Parse("9x6", 0.025);
    for (const std::string side : {"left", "right"}) {
      const std::vector<cv::Mat> images = LoadSide(dir_, side);
      std::vector<BoardView>& views = side == "left" ? left_ : right_;
      for (size_t i = 0; i < images.size(); ++i) {
        views.push_back(DetectBoard(images[i], board_, {}, side + std::to_string(i)));
      }
      size_ = images[0].size();
    }
  }
  std::string dir_;
  BoardSpec board_;
  std::vector<BoardView> left_, right_;
  cv::Size size_;
};

// Goals: per-camera RMS at most 0.45 px, fx within 1 % of OpenCV's 536, baseline 83.6 ± 1 mm.
TEST_F(OpenCVStereoChessboard, IssueGoals) {
  for (const BoardView& v : left_) EXPECT_TRUE(v.found) << v.label << ": " << v.reason;
  for (const BoardView& v : right_) EXPECT_TRUE(v.found) << v.label << ": " << v.reason;
  const StereoBoardCalibration cal = CalibrateStereoBoard(left_, right_, board_, size_);
  double fx_cv[2];
  const double rms_cv[2] = {OpenCVMonoRms(LoadSide(dir_, "left"), &fx_cv[0]),
                            OpenCVMonoRms(LoadSide(dir_, "right"), &fx_cv[1])};
  const BoardCalibration* mono[2] = {&cal.left, &cal.right};
  for (int s = 0; s < 2; ++s) {
    int rejected = 0;
    for (const BoardView& v : mono[s]->views) rejected += v.rejected;
    std::cout << (s ? "right" : "left") << ": RMS " << mono[s]->rms_px << " px over "
              << mono[s]->views_used << " views (" << rejected << " rejected), fx "
              << mono[s]->intrinsics.alpha_u
              << "; OpenCV's calibrateCamera (flags 0, all views) RMS " << rms_cv[s] << " px, fx "
              << fx_cv[s] << "\n";
    EXPECT_LE(mono[s]->rms_px, 0.45);
  }
  EXPECT_NEAR(cal.left.intrinsics.alpha_u, 536.0, 0.01 * 536.0);
  std::cout << "stereo: RMS " << cal.rms_px << " px, baseline " << cal.baseline_m * 1000
            << " mm over " << cal.pairs_used << " pairs\n";
  EXPECT_NEAR(cal.baseline_m, 0.0836, 0.001);
}

TEST_F(OpenCVStereoChessboard, RejectsMismatchedImageCounts) {
  std::vector<BoardView> fewer(right_.begin(), right_.end() - 1);
  try {
    CalibrateStereoBoard(left_, fewer, board_, size_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("13 left and 12 right images"), std::string::npos)
        << e.what();
  }
}

TEST_F(OpenCVStereoChessboard, WrongBoardSizeIsFoundNowhere) {
  const BoardSpec wrong = BoardSpec::Parse("8x5", 0.025);
  std::vector<BoardView> views;
  for (const cv::Mat& im : LoadSide(dir_, "left")) views.push_back(DetectBoard(im, wrong));
  try {
    CalibrateBoard(views, wrong, size_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not found in any of the 13 images"), std::string::npos)
        << e.what();
  }
}

TEST(BoardSpec, ParsesAndNamesBadText) {
  EXPECT_EQ(BoardSpec::Parse("9x6", 0.025).ObjectPoints().size(), 54u);
  EXPECT_EQ(BoardSpec::Parse("charuco:5x7", 0.04).kind, BoardSpec::Kind::kCharuco);
  EXPECT_EQ(BoardSpec::Parse("charuco:5x7", 0.04).ObjectPoints().size(), 24u);
  for (const char* bad : {"9", "9x", "x6", "9x6x2", "nine"}) {
    EXPECT_THROW(BoardSpec::Parse(bad, 0.025), Error) << bad;
  }
  EXPECT_THROW(BoardSpec::Parse("9x6", -1), Error);
}

// A ChArUco board drawn by OpenCV, seen through a known camera at a few poses: the corners
// come back within a tenth of a pixel, and the calibration finds fx.
TEST(CharucoBoard, CalibratesFromSyntheticViews) {
  const BoardSpec board = BoardSpec::Parse("charuco:7x5", 0.04);
  auto charuco = cv::aruco::CharucoBoard::create(
      7, 5, 0.04f, 0.028f, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100));
  cv::Mat flat;
  charuco->draw(cv::Size(1360, 1000), flat, 50, 1);  // 180 px per square, 50 px margin
  // Drawn 4-5x finer than the camera sees it: blur so the warp does not alias.
  cv::GaussianBlur(flat, flat, cv::Size(0, 0), 2.0);
  const double px_per_m = 180 / 0.04;
  const cv::Mat k = (cv::Mat_<double>(3, 3) << 800, 0, 319.5, 0, 800, 239.5, 0, 0, 1);
  std::vector<BoardView> views;
  double corner_err2 = 0;
  int corners = 0;
  const double angles[][3] = {{0, 0, 0},      {0.4, 0, 0.1},    {-0.4, 0.2, 0},
                              {0, 0.5, -0.2}, {0.3, -0.4, 0.3}, {-0.2, -0.3, 0.1}};
  for (const auto& a : angles) {
    cv::Mat rvec = (cv::Mat_<double>(3, 1) << a[0], a[1], a[2]);
    cv::Mat rm;
    cv::Rodrigues(rvec, rm);
    // The board's centre 0.6 m ahead.
    cv::Mat centre = (cv::Mat_<double>(3, 1) << 0.14, 0.10, 0);
    cv::Mat t = (cv::Mat_<double>(3, 1) << 0, 0, 0.6);
    t -= rm * centre;
    // Homography from the drawn image to the camera. The board starts at the left edge of
    // pixel 50, i.e. at 49.5 with pixel centres on integers.
    cv::Mat m_from_px = (cv::Mat_<double>(3, 3) << 1 / px_per_m, 0, -49.5 / px_per_m, 0,
                         1 / px_per_m, -49.5 / px_per_m, 0, 0, 1);
    cv::Mat rt(3, 3, CV_64F);
    rm.col(0).copyTo(rt.col(0));
    rm.col(1).copyTo(rt.col(1));
    t.copyTo(rt.col(2));
    const cv::Mat h = k * rt * m_from_px;
    cv::Mat image;
    cv::warpPerspective(flat, image, h, cv::Size(640, 480), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                        128);
    BoardView v = DetectBoard(image, board);
    ASSERT_TRUE(v.found) << v.reason;
    std::vector<cv::Point2f> truth;
    std::vector<cv::Point3f> obj;
    for (int id : v.ids) obj.push_back(board.ObjectPoints()[id]);
    cv::projectPoints(obj, rvec, t, k, cv::noArray(), truth);
    for (size_t i = 0; i < truth.size(); ++i) {
      corner_err2 += std::pow(cv::norm(truth[i] - v.corners[i]), 2);
      ++corners;
    }
    views.push_back(v);
  }
  const double corner_rms = std::sqrt(corner_err2 / corners);
  BoardCalibrationOptions o;
  o.estimate_tangential = false;
  const BoardCalibration cal = CalibrateBoard(views, board, {640, 480}, o);
  std::cout << "ChArUco: corner error RMS " << corner_rms << " px, calibration RMS " << cal.rms_px
            << " px, fx " << cal.intrinsics.alpha_u << "\n";
  EXPECT_LT(corner_rms, 0.1);
  EXPECT_NEAR(cal.intrinsics.alpha_u, 800, 4);
}

TEST(CornerCoverage, CountsCornersPerCell) {
  BoardView v;
  v.found = true;
  v.corners = {{10, 10}, {630, 470}, {320, 240}, {12, 15}};
  const cv::Mat1i c = CornerCoverage({v}, {640, 480}, 4, 3);
  EXPECT_EQ(c(0, 0), 2);
  EXPECT_EQ(c(2, 3), 1);
  EXPECT_EQ(c(1, 2), 1);
  EXPECT_NEAR(CoverageShare(c), 3.0 / 12, 1e-12);
}

}  // namespace
}  // namespace lookout
