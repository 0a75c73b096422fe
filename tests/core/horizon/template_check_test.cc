// The hull-point template check (ch. 7.2.2) on synthetic patches.
#include "core/horizon/template_check.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// A 2x2 checker of half side `half` at `centre` on grey, or a repeated 6 px checker all over.
cv::Mat Checker(cv::Point centre, int half, bool repeated) {
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar::all(128));
  cv::RNG rng(3);
  cv::Mat noise(image.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const int dx = x - centre.x, dy = y - centre.y;
      bool white;
      if (repeated) {
        white = ((x / 6) + (y / 6)) % 2 == 0;  // period 12 px
      } else {
        if (std::abs(dx) > half || std::abs(dy) > half) continue;
        white = (dx >= 0) == (dy < 0);
      }
      image.at<cv::Vec3b>(y, x) = white ? cv::Vec3b(230, 230, 230) : cv::Vec3b(20, 20, 20);
    }
  }
  return image + noise;
}

TEST(CheckTemplateDistinctiveness, TellsACornerFromARepeatedPatternAndAFlatPatch) {
  const cv::Rect rect(100 - 8, 100 - 8, 17, 17);
  const TemplateDistinctiveness corner =
      CheckTemplateDistinctiveness(Checker({100, 100}, 12, false), rect);
  EXPECT_TRUE(corner.distinct) << corner.reason;
  EXPECT_LT(corner.second_peak, 0.7);
  const TemplateDistinctiveness repeated =
      CheckTemplateDistinctiveness(Checker({100, 100}, 12, true), rect);
  EXPECT_FALSE(repeated.distinct);
  EXPECT_GT(repeated.second_peak, 0.9);
  // The nearest repeat of 6 px squares: one diagonal step (6, 6), or 12 px along an axis.
  const double away = repeated.second_offset_px.norm();
  EXPECT_TRUE(std::abs(away - 6.0 * std::sqrt(2.0)) < 1.0 || std::abs(away - 12.0) < 1.0) << away;
  const cv::Mat flat(200, 200, CV_8UC3, cv::Scalar::all(90));
  const TemplateDistinctiveness none = CheckTemplateDistinctiveness(flat, rect);
  EXPECT_FALSE(none.distinct);
  EXPECT_FALSE(none.reason.empty());
}

}  // namespace
}  // namespace lookout
