#include "core/sim/scenario.h"

#include "core/util/check.h"
#include "core/util/resources.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

// The example of the foundation issue, verbatim.
constexpr const char* kIssueExample = R"(
duration_s: 20
fps: 10
seed: 1
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43}}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 0, period_s: 8}, pitch: {amplitude_deg: 0, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 20}, sea_state: 3, glitter: 0.5, haze_visibility_km: 15}
targets:
  - {name: ferry, length_m: 120, start: {x_m: -800, z_m: 1500}, course_deg: 90, speed_kn: 10}
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ParsesTheIssueExample) {
  const Scenario s = ParseScenario(kIssueExample, "example.yaml");
  EXPECT_EQ(s.FrameCount(), 200);
  EXPECT_DOUBLE_EQ(s.rig.baseline_m, 8.14);
  EXPECT_EQ(s.rig.camera.width_px, 720);
  EXPECT_DOUBLE_EQ(s.environment.haze_visibility_km, 15.0);
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].name, "ferry");
  EXPECT_DOUBLE_EQ(s.targets[0].start_x_m, -800.0);
  EXPECT_DOUBLE_EQ(s.targets[0].speed_kn, 10.0);
}

TEST(Scenario, UnknownKeyIsNamed) {
  const std::string message = ErrorOf("rig: {baseline: 8}\n");
  EXPECT_NE(message.find("s.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("rig.baseline"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key"), std::string::npos) << message;
}

TEST(Scenario, OutOfRangeValueIsNamed) {
  const std::string message = ErrorOf("rig: {camera: {hfov_deg: 190}}\n");
  EXPECT_NE(message.find("rig.camera.hfov_deg"), std::string::npos) << message;
}

TEST(Scenario, BadTargetFieldIsNamedWithItsIndex) {
  const std::string message =
      ErrorOf("targets:\n  - {start: {x_m: 0, z_m: 100}}\n  - {start: {x_m: 0}, speed_kn: 3}\n");
  EXPECT_NE(message.find("targets[1].start.z_m"), std::string::npos) << message;
}

TEST(Scenario, NonNumberIsNamed) {
  const std::string message = ErrorOf("fps: fast\n");
  EXPECT_NE(message.find("fps"), std::string::npos) << message;
}

TEST(Scenario, FixedObstacleCannotMove) {
  const std::string message =
      ErrorOf("targets: [{type: buoy, start: {x_m: 0, z_m: 90}, speed_kn: 2}]\n");
  EXPECT_NE(message.find("targets[0].speed_kn"), std::string::npos) << message;
}

TEST(Scenario, BundledScenariosParse) {
  const Scenario demo = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  EXPECT_GE(demo.targets.size(), 2u);
  EXPECT_NEAR(demo.duration_s, 30.0, 5.0);
}

TEST(Scenario, RigHasTheBaselineAndHeight) {
  const StereoRig rig = ScenarioRig(ParseScenario(kIssueExample, "example.yaml"));
  EXPECT_NEAR(rig.BaselineM(), 8.14, 1e-12);
  EXPECT_NEAR(rig.HeightM(), 20.0, 1e-12);
  EXPECT_NEAR(rig.left.position_ship_m.x(), -4.07, 1e-12);
}

}  // namespace
}  // namespace lookout
