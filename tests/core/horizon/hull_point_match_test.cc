// Template localisation of hull points on synthetic shifted checkers, options and bad input.
#include "core/horizon/hull_point_match.h"

#include "core/util/check.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// A blurred 2x2 checker of side `board` px centred at (cx, cy), its squares turned by 15° on
// the board as the simulator's hull markers are, drawn by area (16 x 16 samples per pixel).
cv::Mat Checker(int w, int h, double cx, double cy, double board, double noise, unsigned seed) {
  const double c = std::cos(15.0 * M_PI / 180.0), s = std::sin(15.0 * M_PI / 180.0);
  cv::Mat img(h, w, CV_32F);
  const int n = 16;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double x = u - 0.5 + (i + 0.5) / n - cx, y = v - 0.5 + (j + 0.5) / n - cy;
          const bool on = std::abs(x) < board / 2 && std::abs(y) < board / 2;
          const double qx = c * x + s * y, qy = -s * x + c * y;
          sum += on ? (((qx > 0) == (qy < 0)) ? 200.0 : 10.0) : 60.0;
        }
      }
      img.at<float>(v, u) = static_cast<float>(sum / (n * n));
    }
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 0.7);
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss(0.0f, static_cast<float>(noise));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) img.at<float>(v, u) += gauss(rng);
  }
  return img;
}

TEST(LocateTemplate, SubPixelShiftOfAChecker) {
  const cv::Mat calib = Checker(80, 80, 40.0, 40.0, 30.0, 0.0, 1);
  const cv::Mat tmpl = calib(cv::Rect(31, 31, 19, 19)).clone();  // centre at (9, 9)
  double sum_sq[2] = {0, 0}, worst[2] = {0, 0};
  int n = 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> shift(-3.0, 3.0);
  for (int trial = 0; trial < 40; ++trial) {
    const double dx = shift(rng), dy = shift(rng);
    const cv::Mat img = Checker(80, 80, 40.0 + dx, 40.0 + dy, 30.0, 1.0, 10 + trial);
    for (int m = 0; m < 2; ++m) {
      HullPointOptions options;
      options.subpixel = m == 0 ? HullSubPixel::kParabola : HullSubPixel::kGaussNewton;
      const TemplateLocation loc = LocateTemplate(img, tmpl, Eigen::Vector2d(31, 31), options);
      ASSERT_TRUE(loc.found) << loc.failure;
      const Eigen::Vector2d err = loc.origin - Eigen::Vector2d(31 + dx, 31 + dy);
      sum_sq[m] += err.squaredNorm() / 2;
      worst[m] = std::max(worst[m], err.cwiseAbs().maxCoeff());
    }
    ++n;
  }
  std::printf(
      "synthetic checker, noise 1 grey: parabola rms %.4f px (worst %.4f), "
      "gauss-newton rms %.4f px (worst %.4f)\n",
      std::sqrt(sum_sq[0] / n), worst[0], std::sqrt(sum_sq[1] / n), worst[1]);
  EXPECT_LT(std::sqrt(sum_sq[1] / n), 0.02);
  EXPECT_LT(worst[1], 0.05);
}

TEST(LocateTemplate, RejectsAFlatPatchAndTheSearchEdge) {
  const cv::Mat calib = Checker(80, 80, 40.0, 40.0, 30.0, 0.0, 1);
  const cv::Mat tmpl = calib(cv::Rect(31, 31, 19, 19)).clone();
  cv::Mat flat(80, 80, CV_32F, cv::Scalar(60.0f));
  cv::Mat noise(80, 80, CV_32F);
  cv::randn(noise, 0.0, 2.0);
  flat += noise;
  const HullPointOptions options;
  EXPECT_FALSE(LocateTemplate(flat, tmpl, Eigen::Vector2d(31, 31), options).found);
  // The checker lies 14 px away: beyond a 10 px search radius.
  const cv::Mat far = Checker(80, 80, 54.0, 40.0, 30.0, 0.0, 2);
  const TemplateLocation loc = LocateTemplate(far, tmpl, Eigen::Vector2d(31, 31), options);
  EXPECT_FALSE(loc.found);
  EXPECT_FALSE(loc.failure.empty());
}

TEST(HullPointOptions, CheckNamesTheField) {
  HullPointOptions o;
  EXPECT_NO_THROW(o.Check());
  o.min_score = 1.5;
  try {
    o.Check();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hull_points.min_score"), std::string::npos) << e.what();
  }
  o = HullPointOptions{};
  o.search_radius_px = 0.0;
  EXPECT_THROW(o.Check(), Error);
  o = HullPointOptions{};
  o.min_points = 1;
  EXPECT_THROW(o.Check(), Error);
}

}  // namespace
}  // namespace lookout
