// Full-resolution refinement of the sea-sky line: column edges of a rendered sub-pixel step, and
// robust line fits to edges on a known line with Gaussian noise and gross outliers.
#include "core/horizon/horizon_refine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kU0 = 400.0;
const ImageLine kTruth{240.25, 0.035};  // v = 240.25 + 0.035 (u - 400)
constexpr double kNoisePx = 0.2;

struct Scene {
  std::vector<ColumnEdge> edges;
  int inliers = 0;
  // 1-sigma of the least-squares line through the inliers alone: v at u0, slope.
  double sigma_v_at_u0 = 0.0, sigma_slope = 0.0;
};

// Columns 0, 2, ..., 798 on kTruth with N(0, kNoisePx) noise, `outlier_share` of them moved
// 5..60 px off the line (a ship's hull, a wave crest).
Scene NoisyColumns(unsigned seed, double outlier_share) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, kNoisePx);
  std::uniform_real_distribution<double> gross(5.0, 60.0);
  constexpr int kColumns = 400;
  std::vector<int> order(kColumns);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<bool> outlier(kColumns, false);
  const int outliers = static_cast<int>(std::lround(outlier_share * kColumns));
  for (int i = 0; i < outliers; ++i) outlier[order[i]] = true;
  Scene s;
  double sum_u = 0.0, sum_uu = 0.0;
  for (int i = 0; i < kColumns; ++i) {
    const double u = 2.0 * i, on_line = kTruth.RowAt(u, kU0);
    if (outlier[i]) {
      s.edges.push_back({u, on_line + (rng() % 2 ? 1.0 : -1.0) * gross(rng), 30.0});
      continue;
    }
    s.edges.push_back({u, on_line + noise(rng), 30.0});
    ++s.inliers;
    sum_u += u - kU0;
    sum_uu += (u - kU0) * (u - kU0);
  }
  // Least squares v = a + b (u - u0): var b = σ² / Sxx, var a = σ² (1/n + mean² / Sxx).
  const double mean = sum_u / s.inliers, sxx = sum_uu - s.inliers * mean * mean;
  s.sigma_slope = kNoisePx / std::sqrt(sxx);
  s.sigma_v_at_u0 = kNoisePx * std::sqrt(1.0 / s.inliers + mean * mean / sxx);
  return s;
}

// 3 sigma of the least-squares estimate, widened by the Tukey biweight's 95 % efficiency.
double Bound(double sigma) { return 3.0 * sigma / std::sqrt(0.95); }

TEST(FitLineRansac, FindsTheLineThroughThirtyPercentOutliers) {
  // From a start 10 px off and level, the line within 3 sigma of least squares on the true
  // inliers, and exactly the 280 true inliers counted (outliers are all >= 5 px off).
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene s = NoisyColumns(seed, 0.3);
    const RobustLineFit fit = FitLineRansac(s.edges, kU0, {230.0, 0.0}, SeaSkyLineOptions{});
    ASSERT_TRUE(fit.ok) << "seed " << seed;
    EXPECT_LT(std::abs(fit.line.v_at_u0 - kTruth.v_at_u0), Bound(s.sigma_v_at_u0))
        << "seed " << seed;
    EXPECT_LT(std::abs(fit.line.slope - kTruth.slope), Bound(s.sigma_slope)) << "seed " << seed;
    EXPECT_EQ(fit.inliers, s.inliers) << "seed " << seed;
    EXPECT_NEAR(fit.rms_px, kNoisePx, 0.2 * kNoisePx) << "seed " << seed;
    std::printf("RANSAC seed %u: v error %.4f (bound %.4f) px, slope error %.2e (bound %.2e)\n",
                seed, fit.line.v_at_u0 - kTruth.v_at_u0, Bound(s.sigma_v_at_u0),
                fit.line.slope - kTruth.slope, Bound(s.sigma_slope));
  }
  EXPECT_FALSE(FitLineRansac({{100.0, 5.0, 1.0}}, kU0, {}, SeaSkyLineOptions{}).ok);
}

TEST(FitLineIrls, NoiseFreeColumnsGiveTheLineExactly) {
  // Exact rows plus 30 % outliers beyond the 3 px reach: both losses return kTruth to 1e-9.
  Scene s = NoisyColumns(7, 0.3);
  for (ColumnEdge& e : s.edges) {
    const double on_line = kTruth.RowAt(e.u, kU0);
    if (std::abs(e.v - on_line) < 1.0) e.v = on_line;
  }
  for (RobustLoss loss : {RobustLoss::kTukey, RobustLoss::kHuber}) {
    SeaSkyLineOptions options;
    options.robust_loss = loss;
    const RobustLineFit fit = FitLineIrls(s.edges, kU0, {240.9, 0.034}, options);
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR(fit.line.v_at_u0, kTruth.v_at_u0, 1e-9);
    EXPECT_NEAR(fit.line.slope, kTruth.slope, 1e-9);
    EXPECT_EQ(fit.inliers, s.inliers);
    EXPECT_NEAR(fit.rms_px, 0.0, 1e-9);
  }
}

TEST(FitLineIrls, HuberWithinTheNoiseBoundFromANearbyStart) {
  // Started 0.8 px and 0.002 off, the Huber fit lands within 3 sigma of least squares.
  for (unsigned seed = 11; seed <= 15; ++seed) {
    const Scene s = NoisyColumns(seed, 0.3);
    SeaSkyLineOptions options;
    options.robust_loss = RobustLoss::kHuber;
    const RobustLineFit fit = FitLineIrls(s.edges, kU0, {241.05, 0.037}, options);
    ASSERT_TRUE(fit.ok);
    EXPECT_LT(std::abs(fit.line.v_at_u0 - kTruth.v_at_u0), Bound(s.sigma_v_at_u0))
        << "seed " << seed;
    EXPECT_LT(std::abs(fit.line.slope - kTruth.slope), Bound(s.sigma_slope)) << "seed " << seed;
    EXPECT_EQ(fit.inliers, s.inliers) << "seed " << seed;
    std::printf("Huber seed %u: v error %.4f (bound %.4f) px, slope error %.2e (bound %.2e)\n",
                seed, fit.line.v_at_u0 - kTruth.v_at_u0, Bound(s.sigma_v_at_u0),
                fit.line.slope - kTruth.slope, Bound(s.sigma_slope));
  }
}

// A bright sky (200) over a dark sea (80) meeting on `line`, rendered with area coverage: each
// pixel (u, v) covers [u - 0.5, u + 0.5] x [v - 0.5, v + 0.5].
cv::Mat RenderStep(const ImageLine& line, double u0, cv::Size size) {
  cv::Mat image(size, CV_8UC1);
  constexpr int kSub = 16;  // sub-columns; the row coverage of each is exact
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) {
      double sea = 0.0;
      for (int s = 0; s < kSub; ++s) {
        const double row = line.RowAt(u - 0.5 + (s + 0.5) / kSub, u0);
        sea += std::clamp(v + 0.5 - row, 0.0, 1.0) / kSub;
      }
      image.at<uchar>(v, u) = cv::saturate_cast<uchar>(200.0 - 120.0 * sea);
    }
  }
  return image;
}

TEST(MeasureColumnEdges, SubPixelRowOfAnAntiAliasedStep) {
  // The step v = 100.37 + 0.02 (u - 320) in a 640 x 200 image, searched around a line 0.63 px
  // and 0.005 off: an edge in each of the 640 columns within 0.1 px of the true row.
  const ImageLine truth{100.37, 0.02};
  const cv::Mat image = RenderStep(truth, 320.0, cv::Size(640, 200));
  const ImageLine start{101.0, 0.015};
  const SeaSkyLineOptions options;
  for (int polarity : {-1, 0}) {  // darker below; either sign
    const ColumnScan scan = MeasureColumnEdges(image, 320.0, start, 5.0, polarity, options);
    EXPECT_EQ(scan.columns_measured, 640);
    EXPECT_EQ(scan.columns_in_view, 640);
    ASSERT_EQ(scan.edges.size(), 640u);
    double worst = 0.0;
    for (const ColumnEdge& e : scan.edges) {
      worst = std::max(worst, std::abs(e.v - truth.RowAt(e.u, 320.0)));
      EXPECT_NEAR(e.strength, 60.0, 6.0);  // 120 levels over the central difference's 2 rows
    }
    std::printf("column edges, polarity %d: worst row error %.4f px\n", polarity, worst);
    EXPECT_LT(worst, 0.1) << "polarity " << polarity;
  }
  // Brighter below is wanted: there is no such edge.
  EXPECT_TRUE(MeasureColumnEdges(image, 320.0, start, 5.0, 1, options).edges.empty());
}

}  // namespace
}  // namespace lookout
