#include "core/detect/salient_points.h"

#include "core/util/check.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

cv::Mat Row(const std::vector<int>& values) {
  cv::Mat m(1, static_cast<int>(values.size()), CV_8UC1);
  for (size_t i = 0; i < values.size(); ++i)
    m.at<uchar>(0, static_cast<int>(i)) = cv::saturate_cast<uchar>(values[i]);
  return m;
}

// Ch. 3.2 written out plainly: the centred moving average (shrinking at the ends), the runs
// of one sign of intensity minus average with their areas, and the crossings between two runs
// that both reach the threshold.
std::vector<SalientPoint> PlainSalientPoints(const cv::Mat& row, const SalientOptions& o) {
  const int w = row.cols, half = o.window_px / 2;
  std::vector<double> diff(w);
  for (int u = 0; u < w; ++u) {
    double sum = 0.0;
    int n = 0;
    for (int k = std::max(0, u - half); k <= std::min(w - 1, u + half); ++k, ++n)
      sum += row.at<uchar>(0, k);
    diff[u] = row.at<uchar>(0, u) - sum / n;
  }
  std::vector<std::pair<int, double>> runs;  // end, area
  double area = std::abs(diff[0]);
  for (int u = 1; u < w; ++u) {
    if ((diff[u] > 0) != (diff[u - 1] > 0)) {
      runs.push_back({u - 1, area});
      area = 0.0;
    }
    area += std::abs(diff[u]);
  }
  runs.push_back({w - 1, area});
  std::vector<SalientPoint> points;
  for (size_t i = 0; i + 1 < runs.size(); ++i) {
    if (runs[i].second < o.min_area || runs[i + 1].second < o.min_area) continue;
    const int u = runs[i].first;
    SalientPoint p;
    p.u = static_cast<float>(u + diff[u] / (diff[u] - diff[u + 1]));
    p.polarity = diff[u + 1] > diff[u] ? +1 : -1;
    p.area_before = static_cast<float>(runs[i].second);
    p.area_after = static_cast<float>(runs[i + 1].second);
    points.push_back(p);
  }
  return points;
}

TEST(DetectSalientPoints, AgreesWithThePlainAlgorithmOnNoisyLines) {
  // Smoothed noise with steps: many crossings, some near the threshold. The fast scan sums
  // areas in 1/256 grey level steps, so areas agree to a few thousandths.
  cv::RNG rng(11);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    cv::Mat row(1, 50 + trial * 37, CV_8UC1);
    rng.fill(row, cv::RNG::UNIFORM, 0, 256);
    cv::Mat smooth;
    cv::blur(row, smooth, cv::Size(1 + 2 * (trial % 4), 1));
    SalientOptions o;
    o.window_px = 3 + 2 * (trial % 7);
    const std::vector<SalientPoint> fast = DetectSalientPoints(smooth, o, cv::Range(0, 1));
    const std::vector<SalientPoint> plain = PlainSalientPoints(smooth, o);
    // A run whose area is within rounding of the threshold may go either way: compare the rest.
    auto near_threshold = [&](const SalientPoint& p) {
      return std::abs(p.area_before - o.min_area) < 0.01 ||
             std::abs(p.area_after - o.min_area) < 0.01;
    };
    size_t i = 0, j = 0;
    while (i < fast.size() && j < plain.size()) {
      if (std::abs(fast[i].u - plain[j].u) < 1e-3f) {
        EXPECT_EQ(fast[i].polarity, plain[j].polarity);
        EXPECT_NEAR(fast[i].area_before, plain[j].area_before, 0.005 * plain[j].area_before + 0.01);
        EXPECT_NEAR(fast[i].area_after, plain[j].area_after, 0.005 * plain[j].area_after + 0.01);
        ++i, ++j, ++compared;
      } else if (fast[i].u < plain[j].u) {
        EXPECT_TRUE(near_threshold(fast[i])) << "extra point at " << fast[i].u;
        ++i;
      } else {
        EXPECT_TRUE(near_threshold(plain[j])) << "missing point at " << plain[j].u;
        ++j;
      }
    }
    EXPECT_EQ(fast.size() - i, 0u);
    EXPECT_EQ(plain.size() - j, 0u);
  }
  EXPECT_GT(compared, 500);
}

TEST(DetectSalientPoints, StepEdgeGivesOnePointWithItsPolarity) {
  std::vector<int> rising(200, 50);
  for (int u = 100; u < 200; ++u) rising[u] = 150;
  const std::vector<SalientPoint> points =
      DetectSalientPoints(Row(rising), SalientOptions{}, cv::Range(0, 1));
  ASSERT_EQ(points.size(), 1u);
  // Intensity meets its centred average midway between the two levels: between 99 and 100.
  EXPECT_NEAR(points[0].u, 99.5, 0.5);
  EXPECT_EQ(points[0].polarity, +1);
  EXPECT_GE(points[0].area_before, 30.0f);
}

TEST(DetectSalientPoints, DarkHullOnBrightSkyGivesMinusThenPlus) {
  std::vector<int> row(300, 200);
  for (int u = 120; u < 180; ++u) row[u] = 60;
  const std::vector<SalientPoint> points =
      DetectSalientPoints(Row(row), SalientOptions{}, cv::Range(0, 1));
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
