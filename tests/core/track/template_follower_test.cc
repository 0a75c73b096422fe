// Template following on a smooth random texture moved by known sub-pixel shifts.
#include "core/track/template_follower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

constexpr int kWidth = 240, kHeight = 180;

// Grey noise blurred to a few pixels' correlation, standard deviation ~30 levels about 128.
cv::Mat SmoothTexture(unsigned seed) {
  cv::Mat noise(kHeight, kWidth, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.5, 2.5, cv::BORDER_REFLECT);
  cv::Scalar mean, sd;
  cv::meanStdDev(noise, mean, sd);
  cv::Mat grey;
  noise.convertTo(grey, CV_32F, 30.0 / sd[0], 128.0 - 30.0 * mean[0] / sd[0]);
  return grey;
}

// `texture` with its content moved by `shift` (a point at p goes to p + shift), as BGR.
cv::Mat Shifted(const cv::Mat& texture, const Eigen::Vector2d& shift) {
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, shift.x(), 0, 1, shift.y());
  cv::Mat moved, grey, bgr;
  cv::warpAffine(texture, moved, m, texture.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  moved.convertTo(grey, CV_8U);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

const cv::Range kAllRows(0, kHeight);

TEST(TemplateFollower, FindsSubPixelShifts) {
  // 8 textures x 12 shifts (whole and fractional, along either axis or both) of the point at
  // (120, 90): RMS error at most 0.1 px and none above 0.25 px (half of the 0.5 px per axis
  // an integer search alone may be off).
  double sum_sq = 0.0, worst = 0.0;
  int n = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const cv::Mat texture = SmoothTexture(seed);
    for (double sx : {0.0, 0.3, -0.45, 3.7}) {
      for (double sy : {0.0, 0.2, -1.6}) {
        TemplateFollower follower;
        ASSERT_TRUE(follower.Start(Shifted(texture, {0, 0}), kAllRows, {120, 90}));
        const auto at = follower.Follow(Shifted(texture, {sx, sy}), kAllRows);
        ASSERT_TRUE(at.has_value()) << "seed " << seed << " shift " << sx << ", " << sy;
        const double error = (*at - Eigen::Vector2d(120 + sx, 90 + sy)).norm();
        EXPECT_LT(error, 0.25) << "seed " << seed << " shift " << sx << ", " << sy;
        sum_sq += error * error;
        worst = std::max(worst, error);
        ++n;
      }
    }
  }
  std::printf("sub-pixel shift error: rms %.3f px, worst %.3f px over %d cases\n",
              std::sqrt(sum_sq / n), worst, n);
  EXPECT_LT(std::sqrt(sum_sq / n), 0.1);
}

TEST(TemplateFollower, AccumulatesSlowSubPixelMotion) {
  // 0.3 px right and 0.2 px down per frame for 20 frames: the point ends at (126, 94). Each
  // renewal of the template adds an independent error of RMS <= 0.1 px (FindsSubPixelShifts),
  // so after k frames it is within 3 x 0.1 sqrt(k) px. (Stuck on its pixel it would be 0.36 k.)
  const Eigen::Vector2d start(120, 90), step(0.3, 0.2);
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const cv::Mat texture = SmoothTexture(seed);
    TemplateFollower follower;
    ASSERT_TRUE(follower.Start(Shifted(texture, {0, 0}), kAllRows, start));
    double error = 0.0;
    for (int k = 1; k <= 20; ++k) {
      const auto at = follower.Follow(Shifted(texture, k * step), kAllRows);
      ASSERT_TRUE(at.has_value()) << "seed " << seed << " frame " << k;
      error = (*at - (start + k * step)).norm();
      EXPECT_LT(error, 0.3 * std::sqrt(k)) << "seed " << seed << " frame " << k;
    }
    std::printf("seed %u: error after 20 frames %.3f px\n", seed, error);
  }
}

TEST(TemplateFollower, KeepsTheSubPixelPointPicked) {
  // A pick at (120.4, 89.7) on a still image stays there, within 0.25 px (the bound of one
  // shift in FindsSubPixelShifts) in each of 3 frames.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const cv::Mat image = Shifted(SmoothTexture(seed), {0, 0});
    TemplateFollower follower;
    ASSERT_TRUE(follower.Start(image, kAllRows, {120.4, 89.7}));
    for (int k = 0; k < 3; ++k) {
      const auto at = follower.Follow(image, kAllRows);
      ASSERT_TRUE(at.has_value());
      EXPECT_LT((*at - Eigen::Vector2d(120.4, 89.7)).norm(), 0.25) << "seed " << seed;
    }
  }
}

TEST(TemplateFollower, RefusesFlatTextureAndTheValidRowsEdge) {
  // Uniform grey has standard deviation 0 < min_texture; a 15 px template centred 5 rows
  // inside the valid rows does not fit.
  const cv::Mat flat(kHeight, kWidth, CV_8UC3, cv::Scalar::all(128));
  TemplateFollower follower;
  EXPECT_FALSE(follower.Start(flat, kAllRows, {120, 90}));
  const cv::Mat image = Shifted(SmoothTexture(4), {0, 0});
  EXPECT_FALSE(follower.Start(image, cv::Range(20, 160), {120, 25}));
  EXPECT_TRUE(follower.Start(image, cv::Range(20, 160), {120, 27}));
  EXPECT_FALSE(TemplateFollower().Follow(image, kAllRows).has_value());  // never started
}

TEST(TemplateFollower, LosesATargetThatLeaves) {
  // A textured patch on a flat background moves out of the image: what is left matches the
  // template no better than its own variance (relative SSD >= 1 > 0.5), so it is lost.
  const cv::Mat texture = SmoothTexture(5);
  cv::Mat patch_image(kHeight, kWidth, CV_8UC3, cv::Scalar::all(128));
  Shifted(texture, {0, 0})(cv::Rect(100, 70, 40, 40))
      .copyTo(patch_image(cv::Rect(100, 70, 40, 40)));
  const cv::Mat empty(kHeight, kWidth, CV_8UC3, cv::Scalar::all(128));
  TemplateFollower follower;
  ASSERT_TRUE(follower.Start(patch_image, kAllRows, {120, 90}));
  EXPECT_FALSE(follower.Follow(empty, kAllRows).has_value());
  // Once its rows are no longer valid (only rows 0..59 are), it is lost as well.
  ASSERT_TRUE(follower.Start(patch_image, kAllRows, {120, 90}));
  EXPECT_FALSE(follower.Follow(patch_image, cv::Range(0, 60)).has_value());
}

}  // namespace
}  // namespace lookout
