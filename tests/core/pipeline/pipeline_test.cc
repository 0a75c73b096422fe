// The whole chain on simulator frames: manual acquisition (ch. 3.4) follows a ship.
#include "core/pipeline/pipeline.h"

#include "core/alert/alert.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/units.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace lookout {
namespace {

TEST(Pipeline, ManualTargetFollowsASimulatedShip) {
  const Scenario scenario = ParseScenario(
      "duration_s: 3\nfps: 10\nseed: 5\n"
      "rig: {camera: {width_px: 720, height_px: 480, hfov_deg: 43}}\n"
      "own_ship: {speed_kn: 8}\n"
      "targets: [{name: ferry, type: ferry, length_m: 100, start: {x_m: -150, z_m: 900},"
      " course_deg: 90, speed_kn: 14}]\n",
      "manual.yaml");
  const StereoSimulator sim(scenario);
  Pipeline pipeline(sim.scene().rig());
  const PipelineOptions options;
  const auto own_ship = [&](const StereoFrame& f) {
    OwnShipInput in;
    in.attitude = sim.scene().AttitudeAt(f.left_time_s);
    in.velocity_mps = Eigen::Vector2d(0.0, scenario.own_ship.speed_kn * kKnotMps);
    return in;
  };
  // Frame 0: no automatic target yet; pick the ship's left end, halfway up its box.
  SimulatedFrame first = sim.Render(0);
  pipeline.ProcessFrame(first.frame, own_ship(first.frame), options);
  const auto box = nlohmann::json::parse(first.truth_json)["targets"][0]["views"]["left"]["box_px"];
  const Eigen::Vector2d pick(box[0].get<double>() + 1.0,
                             0.5 * (box[1].get<double>() + box[3].get<double>()));
  const int id = pipeline.AcquireManualTarget(pick);
  ASSERT_GT(id, 0) << "pick at " << pick.transpose();

  FrameResult last;
  nlohmann::json truth;
  for (int f = 1; f < sim.FrameCount(); ++f) {
    const SimulatedFrame frame = sim.Render(f);
    last = pipeline.ProcessFrame(frame.frame, own_ship(frame.frame), options);
    truth = nlohmann::json::parse(frame.truth_json)["targets"][0];
  }
  const Target* manual = nullptr;
  for (const Target& t : last.targets) {
    if (t.id == id) manual = &t;
  }
  ASSERT_NE(manual, nullptr) << "the manual target was dropped";
  EXPECT_EQ(manual->origin, TargetOrigin::kManual);
  // It follows the ship's left end: within 5 % of the ship's range and inside its extent.
  const double range = truth["range_m"].get<double>();
  EXPECT_NEAR(manual->range_m, range, 0.05 * range);
  const double x = truth["position_m"][0].get<double>();
  EXPECT_NEAR(manual->xz_m.x(), x, 0.5 * 100.0 + 0.05 * range);

  pipeline.CancelTarget(id);
  const SimulatedFrame next = sim.Render(0);
  for (const Target& t : pipeline.ProcessFrame(next.frame, own_ship(next.frame), options).targets) {
    EXPECT_NE(t.id, id);
  }
}

// A live camera lost for half a second: the frames with one image are not measured, the
// targets coast on their tracks (a manual one too), and measuring resumes with both images.
TEST(Pipeline, TargetsCoastWhileOneCameraIsLost) {
  const Scenario scenario = ParseScenario(
      "duration_s: 4\nfps: 10\nseed: 6\n"
      "rig: {camera: {width_px: 720, height_px: 480, hfov_deg: 43}}\n"
      "targets: [{name: ferry, type: ferry, length_m: 100, start: {x_m: -150, z_m: 900},"
      " course_deg: 90, speed_kn: 14}]\n",
      "coast.yaml");
  const StereoSimulator sim(scenario);
  Pipeline pipeline(sim.scene().rig());
  const PipelineOptions options;
  const auto own_ship = [&](const StereoFrame& f) {
    OwnShipInput in;
    in.attitude = sim.scene().AttitudeAt(f.left_time_s);
    in.velocity_mps = Eigen::Vector2d::Zero();
    return in;
  };
  FrameResult result;
  for (int f = 0; f < 25; ++f) {
    const SimulatedFrame frame = sim.Render(f);
    result = pipeline.ProcessFrame(frame.frame, own_ship(frame.frame), options);
  }
  ASSERT_FALSE(result.targets.empty());
  const SimulatedFrame picked = sim.Render(24);
  const auto box =
      nlohmann::json::parse(picked.truth_json)["targets"][0]["views"]["left"]["box_px"];
  const int manual =
      pipeline.AcquireManualTarget({0.5 * (box[0].get<double>() + box[2].get<double>()),
                                    0.5 * (box[1].get<double>() + box[3].get<double>())});
  ASSERT_GT(manual, 0);
  const std::vector<Target> before = result.targets;
  for (int f = 25; f < 30; ++f) {
    SimulatedFrame frame = sim.Render(f);
    frame.frame.right = cv::Mat();  // the right camera is lost
    result = pipeline.ProcessFrame(frame.frame, own_ship(frame.frame), options);
    EXPECT_TRUE(result.points.empty());
    EXPECT_NEAR(result.time_s, frame.frame.left_time_s, 1e-9);
    ASSERT_EQ(result.targets.size(), before.size()) << "frame " << f;
  }
  for (int f = 30; f < 40; ++f) {
    const SimulatedFrame frame = sim.Render(f);
    result = pipeline.ProcessFrame(frame.frame, own_ship(frame.frame), options);
  }
  EXPECT_FALSE(result.points.empty());
  bool manual_alive = false;
  for (const Target& t : result.targets) manual_alive |= t.id == manual;
  EXPECT_TRUE(manual_alive);
  const double truth_range =
      nlohmann::json::parse(sim.Render(39).truth_json)["targets"][0]["range_m"].get<double>();
  bool near_truth = false;
  for (const Target& t : result.targets)
    near_truth |= std::abs(t.range_m - truth_range) < 0.05 * truth_range;
  EXPECT_TRUE(near_truth) << "truth " << truth_range << " m";
}

// Issue 19: a tracked ship that steams out of the cameras' view raises one lost-target warning,
// after it left the view (the truth's view state) and not before; none while it is in view.
TEST(Pipeline, ShipLeavingTheViewRaisesOneLostTargetWarning) {
  const Scenario scenario = ParseScenario(
      "duration_s: 20\nfps: 10\nseed: 19\n"
      "rig: {camera: {width_px: 720, height_px: 480, hfov_deg: 43}}\n"
      "targets: [{name: fast ferry, type: ferry, length_m: 60, start: {x_m: 80, z_m: 700},"
      " course_deg: 90, speed_kn: 30}]\n",
      "leaving.yaml");
  const StereoSimulator sim(scenario);
  Pipeline pipeline(sim.scene().rig());
  const PipelineOptions options;
  double out_of_view_s = NAN;
  std::vector<AlertChange> lost;
  for (int f = 0; f < sim.FrameCount(); ++f) {
    const SimulatedFrame frame = sim.Render(f);
    OwnShipInput in;
    in.attitude = sim.scene().AttitudeAt(frame.frame.left_time_s);
    in.velocity_mps = Eigen::Vector2d::Zero();
    const FrameResult r = pipeline.ProcessFrame(frame.frame, in, options);
    const std::string state =
        nlohmann::json::parse(frame.truth_json)["targets"][0]["views"]["left"]["state"];
    if (std::isnan(out_of_view_s) && state == "out_of_view") out_of_view_s = r.time_s;
    for (const AlertChange& c : r.alert_changes) {
      if (c.cause == "raised" && c.alert.key.identifier == static_cast<int>(AlertKind::kLostTarget))
        lost.push_back(c);
    }
  }
  ASSERT_FALSE(std::isnan(out_of_view_s)) << "the ferry never left the view";
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_GT(lost[0].time_s, out_of_view_s);
  // Lost after lost_after_s without measurements, and a few frames of fading before.
  EXPECT_LT(lost[0].time_s, out_of_view_s + options.tracking.lost_after_s + 2.0);
}

// Issue 25, fault injection: the right camera freezes (its encoder hangs and repeats the last
// image) for 4 s of a 7 s run. The frozen-camera alarm comes 2 s (camera_frozen_s) into it,
// for the right camera only, and is rectified when the images move again; none before.
TEST(Pipeline, AFrozenCameraRaisesItsAlarmAndClearsWhenItMovesAgain) {
  const Scenario scenario = ParseScenario(
      "duration_s: 7\nfps: 10\nseed: 7\n"
      "rig: {camera: {width_px: 320, height_px: 240, hfov_deg: 43}}\n"
      "targets: [{name: ferry, type: ferry, length_m: 100, start: {x_m: -150, z_m: 900},"
      " course_deg: 90, speed_kn: 14}]\n",
      "frozen.yaml");
  const StereoSimulator sim(scenario);
  Pipeline pipeline(sim.scene().rig());
  const PipelineOptions options;
  const AlertKey right_frozen{static_cast<int>(AlertKind::kCameraFrozen), 2};
  cv::Mat last_right;
  int raised_at = -1, cleared_at = -1, left_frozen = 0;
  for (int f = 0; f < 70; ++f) {
    SimulatedFrame frame = sim.Render(f);
    if (f == 20) last_right = frame.frame.right.clone();
    if (f >= 20 && f < 60) frame.frame.right = last_right.clone();  // frozen from frame 20
    OwnShipInput own_ship;
    own_ship.attitude = sim.scene().AttitudeAt(frame.frame.left_time_s);
    own_ship.velocity_mps = Eigen::Vector2d::Zero();
    const FrameResult result = pipeline.ProcessFrame(frame.frame, own_ship, options);
    for (const AlertChange& c : result.alert_changes) {
      if (c.alert.key == right_frozen && c.cause == "raised") raised_at = f;
      if (c.alert.key == right_frozen && c.alert.state == AlertState::kRectifiedUnacknowledged &&
          cleared_at < 0) {
        cleared_at = f;
      }
      left_frozen += c.alert.key.identifier == right_frozen.identifier && c.alert.key.instance == 1;
    }
  }
  // The first repeat is frame 21; 2 s of repeats later, frame 41 (or 42: frame times jitter).
  EXPECT_GE(raised_at, 41);
  EXPECT_LE(raised_at, 42);
  EXPECT_EQ(cleared_at, 60);
  EXPECT_EQ(left_frozen, 0);
}

}  // namespace
}  // namespace lookout
