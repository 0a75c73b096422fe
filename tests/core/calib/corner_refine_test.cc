#include "core/calib/corner_refine.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// A 2x2 checker with its centre at a known sub-pixel point, drawn 8x finer and averaged down.
cv::Mat Checker(const Eigen::Vector2d& centre, double turn_rad) {
  const int s = 8;
  cv::Mat fine(120 * s, 160 * s, CV_8U);
  for (int y = 0; y < fine.rows; ++y) {
    for (int x = 0; x < fine.cols; ++x) {
      const double dx = (x + 0.5) / s - 0.5 - centre.x(), dy = (y + 0.5) / s - 0.5 - centre.y();
      const double a = std::cos(turn_rad) * dx + std::sin(turn_rad) * dy;
      const double b = -std::sin(turn_rad) * dx + std::cos(turn_rad) * dy;
      fine.at<uchar>(y, x) = (a > 0) == (b > 0) ? 220 : 30;
    }
  }
  cv::Mat image;
  cv::resize(fine, image, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  return image;
}

TEST(RefineCorner, FindsTheCheckerCentreFromAClickNearby) {
  const Eigen::Vector2d truth(80.37, 61.81);
  const cv::Mat image = Checker(truth, 0.26);
  double worst = 0;
  for (const Eigen::Vector2d& off :
       {Eigen::Vector2d(1.5, -1.0), Eigen::Vector2d(-2.0, 2.0), Eigen::Vector2d(0, 0)}) {
    const auto p = RefineCorner(image, truth + off);
    ASSERT_TRUE(p.has_value());
    worst = std::max(worst, (*p - truth).norm());
  }
  EXPECT_LT(worst, 0.05);
}

TEST(RefineCorner, RefusesFlatPatchesEdgesAndTheBorder) {
  const cv::Mat flat(120, 160, CV_8U, cv::Scalar(100));
  EXPECT_FALSE(RefineCorner(flat, {80, 60}).has_value());
  cv::Mat edge(120, 160, CV_8U, cv::Scalar(30));
  edge.colRange(80, 160).setTo(220);
  EXPECT_FALSE(RefineCorner(edge, {80, 60}).has_value());
  EXPECT_FALSE(RefineCorner(Checker({80, 60}, 0), {1, 1}).has_value());
  EXPECT_FALSE(RefineCorner(Checker({80, 60}, 0), {std::nan(""), 60}).has_value());
}

}  // namespace
}  // namespace lookout
