// Target alert conditions against hand-made encounters: CPA/TCPA with hysteresis and a
// trusted vector, the guard zone once per target, lost targets, suppression.
#include "core/alert/target_alerts.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;

// A target at (x, z) moving with relative velocity v, with CPA and TCPA computed by hand
// (ComputeEncounter is the tracker's; here the answer is known from the geometry).
Target Moving(int id, Eigen::Vector2d p, Eigen::Vector2d v, double pos_sd_m = 5.0,
              double vel_sd_mps = 0.1) {
  Target t;
  t.id = id;
  t.state = TrackState::kTracking;
  t.xz_m = p;
  t.velocity_rel_mps = v;
  t.range_m = p.norm();
  t.bearing_deg = std::fmod(std::atan2(p.x(), p.y()) * 180.0 / M_PI + 360.0, 360.0);
  t.speed_kn = v.norm() / kKnot;
  const double tc = -p.dot(v) / v.squaredNorm();
  t.tcpa_s = tc;
  t.cpa_m = (p + std::max(tc, 0.0) * v).norm();
  t.covariance.diagonal() << pos_sd_m * pos_sd_m, pos_sd_m * pos_sd_m, vel_sd_mps * vel_sd_mps,
      vel_sd_mps * vel_sd_mps;
  t.vector_valid = true;
  return t;
}

int Count(const std::vector<AlertCondition>& c, AlertKind kind) {
  int n = 0;
  for (const AlertCondition& a : c) n += a.key.identifier == static_cast<int>(kind) ? 1 : 0;
  return n;
}

TEST(CpaWithSd, CrossingTargetMatchesHandGeometry) {
  // 1000 m to starboard and 200 m ahead, crossing ahead to port at 5 m/s: closest 200 m
  // ahead after 200 s. A velocity error of 0.1 m/s along Z moves the CPA by TCPA x 0.1 =
  // 20 m, the 5 m position error along Z by 5 m: s.d. = hypot(20, 5) = 20.6 m.
  const Target crossing = Moving(1, {1000.0, 200.0}, {-5.0, 0.0});
  const auto [cpa, sd] = CpaWithSd(crossing);
  EXPECT_NEAR(cpa, 200.0, 1e-6);
  EXPECT_NEAR(sd, std::hypot(200.0 * 0.1, 5.0), 0.5);
}

TEST(TargetAlerts, CpaAlarmRaisedInsideLimitsAndClearedWithHysteresis) {
  TargetAlertOptions o;  // 463 m, 360 s, clear at 1.2x
  TargetAlerts alerts;
  // Head-on, passing 300 m off at 5 m/s closing from 1500 m: TCPA 300 s.
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(4, {300.0, 1500.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 1);
  // CPA grows to 500 m (above the limit, below 1.2x): the alarm holds.
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(4, {500.0, 1400.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 1);
  // 600 m: above 1.2 x 463 = 555.6 m, rectified.
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(4, {600.0, 1300.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 0);
  // And 500 m again is not enough to raise it anew.
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(4, {500.0, 1200.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 0);
}

TEST(TargetAlerts, NoCpaAlarmOutsideTheLimitsOrOnceItPassed) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  // Close but 10 min away (TCPA 600 s > 360 s).
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(1, {100.0, 3000.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 0);
  // Passed (opening): TCPA < 0.
  EXPECT_EQ(
      Count(alerts.Evaluate({Moving(2, {100.0, -300.0}, {0.0, -5.0})}, o), AlertKind::kCpaTcpa), 0);
  // Acquiring: not yet confirmed.
  Target acquiring = Moving(3, {100.0, 1000.0}, {0.0, -5.0});
  acquiring.state = TrackState::kAcquiring;
  EXPECT_EQ(Count(alerts.Evaluate({acquiring}, o), AlertKind::kCpaTcpa), 0);
  // Tracking with course and speed still provisional (Target::vector_valid false) but its CPA
  // well known: the alarm is due, as the CPA's own s.d. decides (UntrustedVectorRaisesNoAlarm
  // checks the bound itself).
  Target provisional = Moving(5, {100.0, 1000.0}, {0.0, -5.0});
  provisional.vector_valid = false;
  EXPECT_EQ(Count(alerts.Evaluate({provisional}, o), AlertKind::kCpaTcpa), 1);
}

TEST(TargetAlerts, UntrustedVectorRaisesNoAlarm) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  // CPA 100 m in 200 s, but the velocity s.d. of 2 m/s makes the CPA's s.d. ~400 m: no alarm
  // (its CPA could as well be 500 m); once the filter settles (0.1 m/s) it alarms.
  EXPECT_EQ(Count(alerts.Evaluate({Moving(1, {100.0, 1000.0}, {0.0, -5.0}, 5.0, 2.0)}, o),
                  AlertKind::kCpaTcpa),
            0);
  EXPECT_EQ(Count(alerts.Evaluate({Moving(1, {100.0, 990.0}, {0.0, -5.0}, 5.0, 0.1)}, o),
                  AlertKind::kCpaTcpa),
            1);
}

TEST(TargetAlerts, GuardZoneAnnouncesANewTargetOncePerLife) {
  TargetAlertOptions o;
  o.guard_zone = true;
  o.guard_max_range_m = 800.0;
  o.guard_from_deg = 315.0;  // 45 deg either side of ahead
  o.guard_to_deg = 45.0;
  TargetAlerts alerts;
  Target boat = Moving(7, {0.0, 900.0}, {0.0, -1.0}, 5.0, 5.0);  // outside: 900 m
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 0);
  boat.range_m = 700.0;
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 1);
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 1);  // while inside
  boat.bearing_deg = 90.0;                                                 // leaves the sector
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 0);
  boat.bearing_deg = 10.0;  // comes back: the same target is not announced again
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 0);
  boat.first_seen_s = 50.0;  // a new target under the same number is
  EXPECT_EQ(Count(alerts.Evaluate({boat}, o), AlertKind::kGuardZone), 1);
}

TEST(InSector, WrapsThroughAhead) {
  EXPECT_TRUE(InSector(0.0, 315.0, 45.0));
  EXPECT_TRUE(InSector(350.0, 315.0, 45.0));
  EXPECT_FALSE(InSector(90.0, 315.0, 45.0));
  EXPECT_TRUE(InSector(90.0, 45.0, 135.0));
  EXPECT_TRUE(InSector(200.0, 0.0, 0.0));  // an empty sector means all round
}

TEST(TargetAlerts, LostWarningOnlyForATargetTrackedLongEnough) {
  TargetAlertOptions o;  // 10 s
  TargetAlerts alerts;
  Target t = Moving(2, {0.0, 1000.0}, {0.0, -1.0});
  for (double time = 0.0; time <= 12.0; time += 1.0) {
    t.time_s = time;
    alerts.Evaluate({t}, o);
  }
  t.state = TrackState::kLost;
  t.time_s = 13.0;
  EXPECT_EQ(Count(alerts.Evaluate({t}, o), AlertKind::kLostTarget), 1);

  TargetAlerts brief;  // tracked 3 s only, then lost: glitter, not a ship
  Target g = Moving(3, {0.0, 1000.0}, {0.0, -1.0});
  for (double time = 0.0; time <= 3.0; time += 1.0) {
    g.time_s = time;
    brief.Evaluate({g}, o);
  }
  g.state = TrackState::kLost;
  g.time_s = 4.0;
  EXPECT_EQ(Count(brief.Evaluate({g}, o), AlertKind::kLostTarget), 0);
}

TEST(TargetAlerts, SuppressedTargetRaisesNothingUntilItsNumberIsFree) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  const Target t = Moving(4, {300.0, 1500.0}, {0.0, -5.0});
  alerts.Suppress(4, true);
  EXPECT_TRUE(alerts.Evaluate({t}, o).empty());
  EXPECT_TRUE(alerts.suppressed(4));
  alerts.Evaluate({}, o);  // target dropped: the suppression goes with it
  EXPECT_FALSE(alerts.suppressed(4));
  EXPECT_EQ(Count(alerts.Evaluate({t}, o), AlertKind::kCpaTcpa), 1);
}

}  // namespace
}  // namespace lookout
