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

TEST(Scenario, OwnShipNavigationAndAis) {
  const Scenario s = ParseScenario(
      "utc_start: 2025-01-31T23:59:30Z\n"
      "own_ship: {speed_kn: 10, lat_deg: 54.3, lon_deg: 10.2, heading_deg: 300,\n"
      "  yaw: {amplitude_deg: 1.5, period_s: 9},\n"
      "  manoeuvres: [{start_s: 5, end_s: 15, turn_rate_deg_s: -3},\n"
      "               {start_s: 10, end_s: 20, speed_kn: 6}],\n"
      "  nav: {heading_sd_deg: 0.1}}\n"
      "targets:\n"
      "  - {name: Pride of Kent, type: ferry, start: {x_m: 0, z_m: 900},\n"
      "     ais: {mmsi: 235012345}}\n"
      "  - {name: yacht, type: speedboat, start: {x_m: 90, z_m: 700},\n"
      "     ais: {mmsi: 244123456, class: B, name: SEA SPRAY, callsign: PD1234}}\n"
      "  - {name: dinghy, type: speedboat, start: {x_m: 50, z_m: 500}}\n",
      "nav.yaml");
  EXPECT_EQ(s.utc_year, 2025);
  EXPECT_EQ(s.utc_day, 31);
  EXPECT_DOUBLE_EQ(s.utc_seconds_of_day, 86370.0);
  EXPECT_DOUBLE_EQ(s.own_ship.lat_deg, 54.3);
  EXPECT_DOUBLE_EQ(s.own_ship.heading_deg, 300.0);
  EXPECT_DOUBLE_EQ(s.own_ship.yaw.amplitude_deg, 1.5);
  ASSERT_EQ(s.own_ship.manoeuvres.size(), 2u);
  EXPECT_DOUBLE_EQ(s.own_ship.manoeuvres[0].turn_rate_deg_s.value(), -3.0);
  EXPECT_FALSE(s.own_ship.manoeuvres[0].speed_kn);
  EXPECT_DOUBLE_EQ(s.own_ship.manoeuvres[1].speed_kn.value(), 6.0);
  EXPECT_DOUBLE_EQ(s.own_ship.nav.heading_sd_deg, 0.1);
  ASSERT_TRUE(s.targets[0].ais);
  EXPECT_EQ(s.targets[0].ais->mmsi, 235012345u);
  EXPECT_EQ(s.targets[0].ais->name, "PRIDE OF KENT");  // the target's name, upper case
  EXPECT_FALSE(s.targets[0].ais->class_b);
  EXPECT_DOUBLE_EQ(s.targets[0].ais->interval_s, 10.0);
  EXPECT_TRUE(s.targets[1].ais->class_b);
  EXPECT_DOUBLE_EQ(s.targets[1].ais->interval_s, 30.0);
  EXPECT_EQ(s.targets[1].ais->callsign, "PD1234");
  EXPECT_FALSE(s.targets[2].ais);
}

TEST(Scenario, BadNavigationIsNamed) {
  EXPECT_NE(ErrorOf("own_ship: {manoeuvres: [{start_s: 5, end_s: 4, turn_rate_deg_s: 1}]}\n")
                .find("own_ship.manoeuvres[0].end_s: must be after start_s"),
            std::string::npos);
  EXPECT_NE(ErrorOf("own_ship: {manoeuvres: [{start_s: 0, end_s: 10, turn_rate_deg_s: 1},\n"
                    "  {start_s: 5, end_s: 15, turn_rate_deg_s: -1}]}\n")
                .find("own_ship.manoeuvres[1]: turns overlap manoeuvres[0]"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("own_ship: {manoeuvres: [{start_s: 0, end_s: 10}]}\n").find("needs turn_rate_deg_s"),
      std::string::npos);
  EXPECT_NE(ErrorOf("targets: [{start: {x_m: 0, z_m: 90}, ais: {mmsi: 1234567890}}]\n")
                .find("targets[0].ais.mmsi"),
            std::string::npos);
  EXPECT_NE(ErrorOf("targets: [{start: {x_m: 0, z_m: 90}, ais: {mmsi: 1, class: C}}]\n")
                .find("targets[0].ais.class: must be A or B"),
            std::string::npos);
  EXPECT_NE(ErrorOf("targets: [{type: buoy, start: {x_m: 0, z_m: 90}, ais: {mmsi: 1}}]\n")
                .find("aid to navigation"),
            std::string::npos);
  EXPECT_NE(ErrorOf("utc_start: yesterday\n").find("utc_start: must be a UTC time"),
            std::string::npos);
}

TEST(Scenario, RigHasTheBaselineAndHeight) {
  const StereoRig rig = ScenarioRig(ParseScenario(kIssueExample, "example.yaml"));
  EXPECT_NEAR(rig.BaselineM(), 8.14, 1e-12);
  EXPECT_NEAR(rig.HeightM(), 20.0, 1e-12);
  EXPECT_NEAR(rig.left.position_ship_m.x(), -4.07, 1e-12);
}

}  // namespace
}  // namespace lookout
