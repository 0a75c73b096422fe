#include "core/detect/salient_points.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/util/check.h"

namespace lookout {
namespace {

cv::Mat Row(const std::vector<int>& values) {
  cv::Mat m(1, static_cast<int>(values.size()), CV_8UC1);
  for (size_t i = 0; i < values.size(); ++i) m.at<uchar>(0, static_cast<int>(i)) = cv::saturate_cast<uchar>(values[i]);
  return m;
}

TEST(DetectSalientPoints, StepEdgeGivesOnePointWithItsPolarity) {
  std::vector<int> rising(200, 50);
  for (int u = 100; u < 200; ++u) rising[u] = 150;
  const std::vector<SalientPoint> points = DetectSalientPoints(Row(rising), SalientOptions{}, cv::Range(0, 1));
  ASSERT_EQ(points.size(), 1u);
  // Intensity meets its centred average midway between the two levels: between 99 and 100.
  EXPECT_NEAR(points[0].u, 99.5, 0.5);
  EXPECT_EQ(points[0].polarity, +1);
  EXPECT_GE(points[0].area_before, 30.0f);
}

TEST(DetectSalientPoints, DarkHullOnBrightSkyGivesMinusThenPlus) {
  std::vector<int> row(300, 200);
  for (int u = 120; u < 180; ++u) row[u] = 60;
  const std::vector<SalientPoint> points = DetectSalientPoints(Row(row), SalientOptions{}, cv::Range(0, 1));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].polarity, -1);  // bright to dark: the left edge (ch. 6.4)
  EXPECT_EQ(points[1].polarity, +1);
  EXPECT_NEAR(points[0].u, 119.5, 0.6);
  EXPECT_NEAR(points[1].u, 179.5, 0.6);
}

TEST(DetectSalientPoints, WeakRipplesAreNotSalient) {
  std::vector<int> row(300);
  for (int u = 0; u < 300; ++u) row[u] = 120 + ((u / 3) % 2 ? 2 : -2);  // +-2 grey levels
  EXPECT_TRUE(DetectSalientPoints(Row(row), SalientOptions{}, cv::Range(0, 1)).empty());
}

TEST(DetectSalientPoints, AreaThresholdSeparatesWeakFromStrong) {
  std::vector<int> row(200, 100);
  for (int u = 100; u < 200; ++u) row[u] = 106;  // a 6-level step: area ~ 6 * 15 / 4 ~ 22 per side
  SalientOptions options;
  EXPECT_TRUE(DetectSalientPoints(Row(row), options, cv::Range(0, 1)).empty());
  options.min_area = 10.0;
  EXPECT_EQ(DetectSalientPoints(Row(row), options, cv::Range(0, 1)).size(), 1u);
}

TEST(SalientOptions, CheckNamesTheField) {
  SalientOptions options;
  options.window_px = 14;
  try {
    options.Check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("salient.window_px"), std::string::npos);
  }
}

}  // namespace
}  // namespace lookout
