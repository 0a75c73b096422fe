#include "core/sim/scene.h"

#include "core/nav/geodesy.h"
#include "core/sim/scenario.h"
#include "core/util/units.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

Scenario Turning() {
  return ParseScenario(
      "duration_s: 60\n"
      "own_ship: {speed_kn: 10, lat_deg: 54.3, lon_deg: 10.2, heading_deg: 300,\n"
      "  manoeuvres: [{start_s: 10, end_s: 40, turn_rate_deg_s: 3},\n"
      "               {start_s: 20, end_s: 30, speed_kn: 6}]}\n"
      "targets:\n"
      "  - {name: buoy, type: buoy, start: {x_m: 0, z_m: 1000}}\n"
      "  - {name: ferry, type: ferry, start: {x_m: -500, z_m: 1500}, course_deg: 90,"
      " speed_kn: 12}\n",
      "turning.yaml");
}

TEST(SceneModel, OwnShipTurnsAndChangesSpeedAsManoeuvred) {
  const SceneModel scene(Turning());
  EXPECT_NEAR(scene.OwnShipAt(5.0).heading_deg, 300.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(25.0).heading_deg, 345.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(50.0).heading_deg, 30.0, 1e-9);  // 90 deg to starboard
  EXPECT_NEAR(scene.OwnShipAt(25.0).rot_deg_per_min, 180.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(45.0).rot_deg_per_min, 0.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(15.0).speed_kn, 10.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(25.0).speed_kn, 8.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(35.0).speed_kn, 6.0, 1e-9);
  // Straight on at first: 10 kn for 10 s on 300 deg.
  const Eigen::Vector2d at10 = scene.OwnShipAt(10.0).east_north_m;
  EXPECT_NEAR(at10.norm(), 100.0 * kKnotMps, 1e-6);
  EXPECT_NEAR(std::atan2(at10.x(), at10.y()) * 180.0 / M_PI, -60.0, 1e-6);
  // The track is continuous and moves at the speed over ground along the course.
  for (double t : {12.3, 24.97, 39.99}) {
    const OwnShipPose a = scene.OwnShipAt(t), b = scene.OwnShipAt(t + 0.01);
    const Eigen::Vector2d v = (b.east_north_m - a.east_north_m) / 0.01;
    EXPECT_NEAR(v.norm(), a.speed_kn * kKnotMps, 0.01) << t;
    EXPECT_NEAR(std::remainder(std::atan2(v.x(), v.y()) * 180.0 / M_PI - a.cog_deg, 360.0), 0.0,
                0.1)
        << t;
  }
  // Latitude and longitude on the tangent plane at the start position.
  const LatLon start = scene.OwnPositionAt(0.0);
  EXPECT_NEAR(start.lat_deg, 54.3, 1e-9);
  EXPECT_NEAR(RangeBearingTo(start, scene.OwnPositionAt(10.0)).range_m, 100.0 * kKnotMps, 0.01);
}

TEST(SceneModel, SceneTurnsAboutOwnShipWhileTargetsMoveOnTheEarth) {
  const SceneModel scene(Turning());
  for (double t : {0.0, 15.0, 33.3, 55.0}) {
    const OwnShipPose own = scene.OwnShipAt(t);
    // The buoy stays where it is on the ground; in the world frame it lies at its true range
    // and at its true bearing less own heading.
    const VesselTrack buoy = scene.VesselTrackAt(0, t);
    const Eigen::Vector2d d = buoy.east_north_m - own.east_north_m;
    EXPECT_NEAR((buoy.east_north_m - scene.VesselTrackAt(0, 0.0).east_north_m).norm(), 0.0, 1e-9);
    const VesselPose pose = scene.VesselAt(0, t);
    const Eigen::Vector2d xz(pose.position_world.x(), pose.position_world.z());
    EXPECT_NEAR(xz.norm(), d.norm(), 1e-6) << t;
    const double true_bearing = std::atan2(d.x(), d.y()) * 180.0 / M_PI;
    const double relative = std::atan2(xz.x(), xz.y()) * 180.0 / M_PI;
    EXPECT_NEAR(std::remainder(relative - (true_bearing - own.heading_deg), 360.0), 0.0, 1e-9) << t;
    // The ferry keeps its true course; relative to own heading it turns the other way.
    const VesselPose ferry = scene.VesselAt(1, t);
    EXPECT_NEAR(scene.VesselTrackAt(1, t).course_deg, 30.0, 1e-9);  // 300 + 90
    EXPECT_NEAR(std::remainder(ferry.course_deg - (30.0 - own.heading_deg), 360.0), 0.0, 1e-9);
  }
  // At t = 0 the targets are where the scenario puts them, relative to own heading.
  const VesselPose ferry = scene.VesselAt(1, 0.0);
  EXPECT_NEAR(ferry.position_world.x(), -500.0, 1e-6);
  EXPECT_NEAR(ferry.position_world.z(), 1500.0, 1e-6);
  EXPECT_NEAR(scene.TurnedDeg(50.0), 90.0, 1e-9);
}

TEST(SceneModel, YawSwingsTheHeadingAboutTheCourse) {
  const SceneModel scene(ParseScenario(
      "own_ship: {speed_kn: 10, heading_deg: 90, yaw: {amplitude_deg: 2, period_s: 8}}\n",
      "yaw.yaml"));
  const OwnShipPose at2 = scene.OwnShipAt(2.0);  // a quarter period: the full swing
  EXPECT_NEAR(at2.heading_deg, 92.0, 1e-9);
  EXPECT_NEAR(at2.cog_deg, 90.0, 1e-9);
  EXPECT_NEAR(scene.OwnShipAt(0.0).rot_deg_per_min, 60.0 * 2.0 * 2.0 * M_PI / 8.0, 1e-9);
}

}  // namespace
}  // namespace lookout
