// Own-ship attitude from the sea-sky line on simulator frames (ch. 7.2.3, 7.3), against the
// simulator's truth.
#include "core/horizon/ship_motion.h"

#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct AttitudeErrors {
  int frames = 0;
  double median_roll = 0, worst_roll = 0, median_pitch = 0, worst_pitch = 0;
};

// Attitude from the sea-sky line over 8 s of a ship rolling 15 deg and pitching 5 deg, in
// glitter, against the simulator's truth. `sun_azimuth_deg` relative to the bow.
AttitudeErrors RollingShipErrors(double sun_azimuth_deg) {
  const Scenario scenario = ParseScenario(
      "duration_s: 8\nfps: 5\nseed: 21\n"
      "rig: {camera: {width_px: 720, height_px: 480, hfov_deg: 43}, misalignment_deg: 0.2,"
      " vibration_deg: 0.005}\n"
      "own_ship: {speed_kn: 10, roll: {amplitude_deg: 15, period_s: 8},"
      " pitch: {amplitude_deg: 5, period_s: 12, phase_deg: 40}}\n"
      "environment: {sea_state: 4, glitter: 0.7, sun: {elevation_deg: 30, azimuth_deg: " +
          std::to_string(sun_azimuth_deg) +
          "}}\n"
          "targets: [{name: ferry, type: ferry, length_m: 120, start: {x_m: -200, z_m: 1800},"
          " course_deg: 90, speed_kn: 14}]\n",
      "rolling.yaml");
  const StereoSimulator sim(scenario);
  ShipMotionEstimator estimator(sim.scene().rig(), nullptr);
  const MotionOptions options;
  std::vector<double> roll_err, pitch_err;
  AttitudeErrors e;
  for (int f = 0; f < sim.FrameCount(); ++f) {
    const SimulatedFrame frame = sim.Render(f);
    const ShipMotion m = estimator.Estimate(frame.frame, std::nullopt, options);
    EXPECT_EQ(m.source, AttitudeSource::kHorizon)
        << "frame " << f << ": left " << (m.lines[0].found ? "found" : m.lines[0].reason)
        << ", right " << (m.lines[1].found ? "found" : m.lines[1].reason);
    if (m.source != AttitudeSource::kHorizon) continue;
    EXPECT_EQ(m.estimate.cameras_used, 2) << "frame " << f;
    const Attitude truth = sim.scene().AttitudeAt(frame.frame.left_time_s);
    roll_err.push_back(std::abs(m.attitude.roll_deg - truth.roll_deg));
    pitch_err.push_back(std::abs(m.attitude.pitch_deg - truth.pitch_deg));
    e.worst_roll = std::max(e.worst_roll, roll_err.back());
    e.worst_pitch = std::max(e.worst_pitch, pitch_err.back());
  }
  e.frames = static_cast<int>(roll_err.size());
  if (e.frames == 0) return e;
  e.median_roll = Median(roll_err);
  e.median_pitch = Median(pitch_err);
  std::printf(
      "attitude from the sea-sky line, %d frames, roll 15 deg, pitch 5 deg, sun %.0f deg off "
      "the bow: roll error median %.4f worst %.4f deg, pitch error median %.4f worst %.4f deg\n",
      e.frames, sun_azimuth_deg, e.median_roll, e.worst_roll, e.median_pitch, e.worst_pitch);
  return e;
}

// Issue 5's goal: roll and pitch within 0.1 deg while the ship rolls up to 15 deg, in glitter.
TEST(ShipMotionEstimator, RollAndPitchFromTheSeaSkyLineWithinATenthOfADegree) {
  const AttitudeErrors e = RollingShipErrors(45.0);
  ASSERT_EQ(e.frames, 40);
  EXPECT_LT(e.worst_roll, 0.1);
  EXPECT_LT(e.worst_pitch, 0.1);
}

// The same with the sun's glitter path on the sea-sky line in view (sun 20 deg off the bow,
// inside the 43 deg field): clipped glitter moved the edge and biased roll by 0.094 deg in both
// cameras alike until the detector skipped clipped columns (SeaSkyLineOptions::skip_saturated).
TEST(ShipMotionEstimator, RollAndPitchWithinATenthOfADegreeWithTheSunPathInView) {
  const AttitudeErrors e = RollingShipErrors(20.0);
  ASSERT_EQ(e.frames, 40);
  EXPECT_LT(e.worst_roll, 0.1);
  EXPECT_LT(e.worst_pitch, 0.1);
}

// No sea-sky line (the cameras see only sea): the last attitude is held, then level.
TEST(ShipMotionEstimator, WithoutALineTheLastAttitudeIsHeldThenLevel) {
  const Scenario scenario = ParseScenario(
      "duration_s: 4\nfps: 5\nseed: 3\n"
      "rig: {camera: {width_px: 720, height_px: 480, hfov_deg: 43}}\n"
      "own_ship: {roll: {amplitude_deg: 4, period_s: 8}}\n",
      "level.yaml");
  const StereoSimulator sim(scenario);
  ShipMotionEstimator estimator(sim.scene().rig(), nullptr);
  MotionOptions options;
  options.hold_s = 0.5;
  const ShipMotion first = estimator.Estimate(sim.Render(2).frame, std::nullopt, options);
  ASSERT_EQ(first.source, AttitudeSource::kHorizon);
  // A grey frame: fog, or a ship filling the view.
  StereoFrame fog = sim.Render(3).frame;
  fog.left.setTo(cv::Scalar::all(128));
  fog.right.setTo(cv::Scalar::all(128));
  const ShipMotion held = estimator.Estimate(fog, std::nullopt, options);
  EXPECT_EQ(held.source, AttitudeSource::kHeld);
  EXPECT_FALSE(held.lines[0].found);
  EXPECT_DOUBLE_EQ(held.attitude.roll_deg, first.attitude.roll_deg);
  fog.left_time_s += 1.0;
  fog.right_time_s += 1.0;
  const ShipMotion level = estimator.Estimate(fog, std::nullopt, options);
  EXPECT_EQ(level.source, AttitudeSource::kLevel);
  EXPECT_EQ(level.attitude.roll_deg, 0.0);
  // A given attitude (an IMU) is used as is.
  const ShipMotion given = estimator.Estimate(fog, Attitude{1.5, -0.5}, options);
  EXPECT_EQ(given.source, AttitudeSource::kGiven);
  EXPECT_EQ(given.attitude.pitch_deg, -0.5);
}

}  // namespace
}  // namespace lookout
