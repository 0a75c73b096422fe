// The measurement chain on simulator frames, scored point by point against ground truth: each
// verified point's left pixel is traced back into the simulated scene to find what it really
// saw, and its disparity compared with that surface point's.
#include "core/pipeline/measurement.h"

#include "core/eval/measurement_score.h"
#include "core/geometry/error_model.h"
#include "core/sim/frame_renderer.h"
#include "core/util/check.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

Scenario TwoShips(double glitter) {
  Scenario s = ParseScenario(
      "duration_s: 1\nfps: 10\nseed: 11\n"
      "rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: "
      "43}}\n"
      "own_ship: {speed_kn: 10}\n"
      "environment: {sun: {elevation_deg: 35, azimuth_deg: 140}, sea_state: 3, clouds: 0.2}\n"
      "targets:\n"
      "  - {name: near, type: ferry, length_m: 110, start: {x_m: -120, z_m: 1000}, course_deg: 80, "
      "speed_kn: 12}\n"
      "  - {name: far, type: cargo, length_m: 190, start: {x_m: 180, z_m: 2000}, course_deg: 260, "
      "speed_kn: 14}\n",
      "two_ships.yaml");
  s.environment.glitter = glitter;
  if (glitter > 0.5) {  // the sun low ahead: its glitter path runs through the view
    s.environment.sun_azimuth_deg = 5.0;
    s.environment.sun_elevation_deg = 15.0;
    s.environment.sea_state = 4;
  }
  return s;
}

struct Score {
  int on_target = 0, off_target = 0;
  double disparity_sq[2] = {0, 0}, range_sq_percent[2] = {0, 0};
  int n[2] = {0, 0};
};

Score Measure(const Scenario& scenario, int frames, const MeasurementOptions& options = {}) {
  const StereoSimulator sim(scenario);
  StereoMeasurement measurement(sim.scene().rig());
  Score score;
  for (int f = 0; f < frames; ++f) {
    const SimulatedFrame frame = sim.Render(f);
    const FrameResult result =
        measurement.Measure(frame.frame, sim.scene().AttitudeAt(frame.frame.left_time_s), options);
    const std::vector<PointTruth> truths = ScorePoints(sim.scene(), measurement.rectification(),
                                                       result, f, options.match.window_px / 2);
    for (size_t i = 0; i < truths.size(); ++i) {
      const PointTruth& truth = truths[i];
      if (!truth.on_target) {
        ++score.off_target;
        continue;
      }
      ++score.on_target;
      const MeasuredPoint& p = result.points[i];
      const int k = truth.vessel;
      score.disparity_sq[k] += std::pow(p.match.disparity_px - truth.disparity_px, 2);
      score.range_sq_percent[k] += std::pow(100.0 * (p.range_m - truth.range_m) / truth.range_m, 2);
      ++score.n[k];
    }
  }
  return score;
}

TEST(StereoMeasurement, DisparityAndRangeErrorOnSimulatedShips) {
  const Score score = Measure(TwoShips(0.0), 3);
  const StereoErrorModel model{8.14, 43.0, 720, 0.1};
  const double ranges[2] = {1000.0, 2000.0};
  for (int k = 0; k < 2; ++k) {
    ASSERT_GE(score.n[k], 10) << "too few points on target " << k;
    const double disparity_rms = std::sqrt(score.disparity_sq[k] / score.n[k]);
    const double range_rms = std::sqrt(score.range_sq_percent[k] / score.n[k]);
    std::printf(
        "target at %.0f m: %d points, disparity RMS %.3f px, range RMS %.2f %% (theory %.2f %%)\n",
        ranges[k], score.n[k], disparity_rms, range_rms, model.RangeErrorPercent(ranges[k]));
    EXPECT_LT(disparity_rms, 0.1);
    EXPECT_LT(range_rms, 1.5 * model.RangeErrorPercent(ranges[k]));
  }
  EXPECT_GT(score.on_target, 0.95 * (score.on_target + score.off_target));
}

TEST(StereoMeasurement, FewVerifiedPointsOnGlitter) {
  const Score score = Measure(TwoShips(1.0), 5);
  const double share = double(score.on_target) / std::max(1, score.on_target + score.off_target);
  std::printf("glitter-heavy: %d on targets, %d off (%.1f %% on targets)\n", score.on_target,
              score.off_target, 100.0 * share);
  // The goal of the measurement issue: 95 % with the sun low ahead and sea state 4.
  EXPECT_GT(share, 0.95);
}

// The demo's fishing boat: 22 m long, 600 m off, dark against the sun's glitter path. Nearly
// every template on it holds clipped glints, so the plain SSD rejects them as saturated;
// the glare cost (GlareSsd) must find the boat and measure it.
Scenario BoatInGlitter() {
  return ParseScenario(
      "duration_s: 1\nfps: 10\nseed: 7\n"
      "rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: "
      "43}}\n"
      "own_ship: {speed_kn: 12}\n"
      "environment: {sun: {elevation_deg: 25, azimuth_deg: 15}, sea_state: 3, glitter: 0.5, "
      "clouds: 0.35}\n"
      "targets:\n"
      "  - {name: fishing boat, type: fishing, length_m: 22, start: {x_m: 150, z_m: 600}, "
      "course_deg: 200, speed_kn: 7}\n",
      "boat_in_glitter.yaml");
}

TEST(StereoMeasurement, MeasuresASmallBoatAgainstSunGlitter) {
  constexpr int kFrames = 5;
  MeasurementOptions plain;
  plain.match.glare_min_dark_share = 1.0;  // no glare cost
  const Score without = Measure(BoatInGlitter(), kFrames, plain);
  const Score with = Measure(BoatInGlitter(), kFrames, MeasurementOptions());
  const double rms = std::sqrt(with.disparity_sq[0] / std::max(1, with.n[0]));
  const double range_rms = std::sqrt(with.range_sq_percent[0] / std::max(1, with.n[0]));
  std::printf(
      "boat in glitter: %d points without the glare cost, %d with (%d off target), disparity "
      "RMS %.3f px, range RMS %.2f %%\n",
      without.n[0], with.n[0], with.off_target, rms, range_rms);
  EXPECT_LT(without.n[0], kFrames);   // under one point a frame: the boat is not seen
  EXPECT_GE(with.n[0], 3 * kFrames);  // enough for the tracker to hold it
  EXPECT_EQ(with.off_target, 0);
  // Glints bloom into the boat's outline differently in each view: a few tenths of a pixel,
  // 1 to 3 % of range at 600 m, where the plain SSD measures nothing at all.
  EXPECT_LT(rms, 0.4);
}

TEST(StereoMeasurement, RightRowsRectifiedLaterMeasureAsAWholeRectifiedPair) {
  // In sun glitter most rows are never searched, so the right image is rectified on few of
  // them. MeasurePoint rectifies the rows it needs afterwards: a frame's own points measure
  // as in the frame, and points on other rows as matching the whole rectified pair does.
  const StereoSimulator sim(TwoShips(1.0));
  const SimulatedFrame frame = sim.Render(0);
  StereoMeasurement lazy(sim.scene().rig());
  MeasurementOptions options;
  options.adjust_colors = false;  // so that the reference below is the plain rectified pair
  const FrameResult result =
      lazy.Measure(frame.frame, sim.scene().AttitudeAt(frame.frame.left_time_s), options);
  ASSERT_FALSE(result.points.empty());
  for (const MeasuredPoint& p : result.points) {
    const auto again = lazy.MeasurePoint(Eigen::Vector2d(p.match.u, p.match.v), options);
    ASSERT_TRUE(again.has_value());
    EXPECT_NEAR(again->match.disparity_px, p.match.disparity_px, 1e-4);
  }
  const StereoRectification& rect = lazy.rectification();
  const cv::Range rows = lazy.rectified_rows();
  const cv::Mat left = rect.Rectify(Side::kLeft, frame.frame.left).rowRange(rows);
  const cv::Mat right = rect.Rectify(Side::kRight, frame.frame.right).rowRange(rows);
  MatchOptions single = options.match;
  single.min_row_support = 0;
  int compared = 0;
  for (const MeasuredPoint& p : result.points) {
    for (int dv : {-9, -5, 5, 9}) {
      const int v = p.match.v + dv;
      const auto lazily = lazy.MeasurePoint(Eigen::Vector2d(p.match.u, v), options);
      SalientPoint point;
      point.u = static_cast<float>(p.match.u);
      point.v = v - rows.start;
      const MatchResult whole =
          MatchSalientPoints(left, right, {point}, single, rect.focal_px(), rect.baseline_m());
      const bool found = !whole.matches.empty() && whole.matches[0].disparity_px > 0.0f;
      ASSERT_EQ(lazily.has_value(), found) << "at " << p.match.u << ", " << v;
      if (found) {
        EXPECT_NEAR(lazily->match.disparity_px, whole.matches[0].disparity_px, 1e-4);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 5);
}

TEST(MeasurementOptions, CheckRejectsABadBand) {
  MeasurementOptions options;
  options.band_top_px = 200;
  options.band_bottom_px = 100;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
