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
  TargetAlertOptions o;   // 463 m, 360 s, clear at 1.2x
  o.clear_after_s = 0.0;  // the factor alone (CpaAlarmHeldThroughBriefSwings: the time)
  TargetAlerts alerts;
  // Head-on, passing 300 m off at 5 m/s closing from 1500 m: TCPA 300 s.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(4, {300.0, 1500.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            1);
  // CPA grows to 500 m (above the limit, below 1.2x): the alarm holds.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(4, {500.0, 1400.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            1);
  // 600 m: above 1.2 x 463 = 555.6 m, rectified.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(4, {600.0, 1300.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            0);
  // And 500 m again is not enough to raise it anew.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(4, {500.0, 1200.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            0);
}

TEST(TargetAlerts, CpaAlarmHeldThroughBriefSwings) {
  TargetAlertOptions o;  // clear after 3 s outside 1.2x the limits
  TargetAlerts alerts;
  const Target inside = Moving(4, {300.0, 1500.0}, {0.0, -5.0});  // TCPA 300 s
  const Target swung = Moving(4, {300.0, 1500.0}, {0.0, -3.0});   // TCPA 500 s > 432 s
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {inside}, o), AlertKind::kCpaTcpa), 1);
  // An early vector's TCPA swings out for a frame and back: one alarm all along.
  EXPECT_EQ(Count(alerts.Evaluate(0.1, {swung}, o), AlertKind::kCpaTcpa), 1);
  EXPECT_EQ(Count(alerts.Evaluate(0.2, {inside}, o), AlertKind::kCpaTcpa), 1);
  // Out for good from 1 s: held until 3 s have passed, then rectified.
  EXPECT_EQ(Count(alerts.Evaluate(1.0, {swung}, o), AlertKind::kCpaTcpa), 1);
  EXPECT_EQ(Count(alerts.Evaluate(3.9, {swung}, o), AlertKind::kCpaTcpa), 1);
  EXPECT_EQ(Count(alerts.Evaluate(4.0, {swung}, o), AlertKind::kCpaTcpa), 0);
  EXPECT_EQ(Count(alerts.Evaluate(4.1, {swung}, o), AlertKind::kCpaTcpa), 0);
}

TEST(TargetAlerts, NoCpaAlarmOutsideTheLimitsOrOnceItPassed) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  // Close but 10 min away (TCPA 600 s > 360 s).
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(1, {100.0, 3000.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            0);
  // Passed (opening): TCPA < 0.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(2, {100.0, -300.0}, {0.0, -5.0})}, o),
                  AlertKind::kCpaTcpa),
            0);
  // Acquiring: not yet confirmed.
  Target acquiring = Moving(3, {100.0, 1000.0}, {0.0, -5.0});
  acquiring.state = TrackState::kAcquiring;
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {acquiring}, o), AlertKind::kCpaTcpa), 0);
  // Tracking with course and speed still provisional (Target::vector_valid false) but its CPA
  // well known: the alarm is due, as the CPA's own s.d. decides (UntrustedVectorRaisesNoAlarm
  // checks the bound itself).
  Target provisional = Moving(5, {100.0, 1000.0}, {0.0, -5.0});
  provisional.vector_valid = false;
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {provisional}, o), AlertKind::kCpaTcpa), 1);
}

TEST(TargetAlerts, UntrustedVectorRaisesNoAlarm) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  // CPA 100 m in 200 s, but the velocity s.d. of 2 m/s makes the CPA's s.d. ~400 m: no alarm
  // (its CPA could as well be 500 m); once the filter settles (0.1 m/s) it alarms.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(1, {100.0, 1000.0}, {0.0, -5.0}, 5.0, 2.0)}, o),
                  AlertKind::kCpaTcpa),
            0);
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {Moving(1, {100.0, 990.0}, {0.0, -5.0}, 5.0, 0.1)}, o),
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
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 0);
  boat.range_m = 700.0;
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 1);
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 1);  // while inside
  boat.bearing_deg = 90.0;                                                      // leaves the sector
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 0);
  boat.bearing_deg = 10.0;  // comes back: the same target is not announced again
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 0);
  boat.first_seen_s = 50.0;  // a new target under the same number is
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {boat}, o), AlertKind::kGuardZone), 1);
}

// An AIS station at (x, z) closing with relative velocity v, placed (own position and heading
// known), CPA and TCPA by hand as Moving's.
AisContact Station(uint32_t mmsi, Eigen::Vector2d p, Eigen::Vector2d v, int fused_target = 0) {
  const Target t = Moving(0, p, v);
  AisContact c;
  c.mmsi = mmsi;
  c.name = "NORDIC TRADER";
  c.placed = true;
  c.xz_m = p;
  c.velocity_rel_mps = v;
  c.range_m = t.range_m;
  c.bearing_deg = t.bearing_deg;
  c.speed_kn = t.speed_kn;
  c.cpa_m = t.cpa_m;
  c.tcpa_s = t.tcpa_s;
  c.fused_target = fused_target;
  return c;
}

const AlertCondition* Find(const std::vector<AlertCondition>& c, AlertKind kind) {
  for (const AlertCondition& a : c) {
    if (a.key.identifier == static_cast<int>(kind)) return &a;
  }
  return nullptr;
}

TEST(TargetAlerts, AisOnlyStationAlarmsNamedAndClearsWithHysteresis) {
  TargetAlertOptions o;
  o.clear_after_s = 0.0;
  TargetAlerts alerts;
  // Astern, out of the cameras' view, overtaking 300 m off at 5 m/s from 1500 m: TCPA 300 s.
  const auto first =
      alerts.Evaluate(0.0, {}, o, {Station(636012345, {300.0, -1500.0}, {0.0, 5.0})});
  const AlertCondition* alarm = Find(first, AlertKind::kAisCpaTcpa);
  ASSERT_NE(alarm, nullptr);
  EXPECT_EQ(alarm->key.instance, 12345);  // the MMSI's last six digits (ALF: 1..999999)
  EXPECT_EQ(alarm->priority, AlertPriority::kAlarm);
  EXPECT_EQ(alarm->category, AlertCategory::kA);
  EXPECT_EQ(alarm->text, "AIS NORDIC TRADER CPA 0.16 NM in 5.0 min");
  // 500 m: above the limit, within 1.2x: held; 600 m: rectified; 500 m again: not raised anew.
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {}, o, {Station(636012345, {500.0, -1400.0}, {0.0, 5.0})}),
                  AlertKind::kAisCpaTcpa),
            1);
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {}, o, {Station(636012345, {600.0, -1300.0}, {0.0, 5.0})}),
                  AlertKind::kAisCpaTcpa),
            0);
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {}, o, {Station(636012345, {500.0, -1200.0}, {0.0, 5.0})}),
                  AlertKind::kAisCpaTcpa),
            0);
  // Not placed (no own position), lost, or beyond max_range_m: nothing.
  AisContact unplaced = Station(211000001, {100.0, 1000.0}, {0.0, -5.0});
  unplaced.placed = false;
  AisContact lost = Station(211000002, {100.0, 1000.0}, {0.0, -5.0});
  lost.lost = true;
  const AisContact far = Station(211000003, {100.0, 4500.0}, {0.0, -15.0});
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {}, o, {unplaced, lost, far}), AlertKind::kAisCpaTcpa), 0);
}

TEST(TargetAlerts, OneAlarmPerShipThroughTheFusion) {
  TargetAlertOptions o;
  o.clear_after_s = 0.0;
  // A station that alarmed while AIS only keeps its alarm (same key) once camera target 6 is
  // fused with it, judged on the camera's CPA; the camera target raises no second one.
  TargetAlerts alerts;
  const AisContact alone = Station(211876540, {300.0, 1500.0}, {0.0, -5.0});
  const int key = AisAlertInstance(211876540);
  ASSERT_EQ(Count(alerts.Evaluate(0.0, {}, o, {alone}), AlertKind::kAisCpaTcpa), 1);
  const Target camera = Moving(6, {310.0, 1480.0}, {0.0, -5.0});
  const auto fused =
      alerts.Evaluate(0.0, {camera}, o, {Station(211876540, {300.0, 1480.0}, {0.0, -5.0}, 6)});
  EXPECT_EQ(Count(fused, AlertKind::kCpaTcpa), 0);
  ASSERT_EQ(Count(fused, AlertKind::kAisCpaTcpa), 1);
  EXPECT_EQ(Find(fused, AlertKind::kAisCpaTcpa)->key.instance, key);
  EXPECT_EQ(Find(fused, AlertKind::kAisCpaTcpa)->text,
            "Target 6 CPA 0.17 NM in 4.9 min NORDIC TRADER");
  // The camera's CPA opens past 1.2x the limit: rectified, and not raised again by either.
  const Target opened = Moving(6, {700.0, 1400.0}, {0.0, -5.0});
  const AisContact with = Station(211876540, {300.0, 1400.0}, {0.0, -5.0}, 6);
  EXPECT_TRUE(alerts.Evaluate(0.0, {opened}, o, {with}).empty());

  // Fused with a camera target whose CPA is not yet trusted (velocity s.d. 2 m/s): the
  // station's CPA raises the ship's alarm at once, under the station's key.
  TargetAlerts early;
  const Target untrusted = Moving(6, {310.0, 1480.0}, {0.0, -5.0}, 5.0, 2.0);
  ASSERT_FALSE(CpaTrusted(untrusted, o));
  const auto by_ais =
      early.Evaluate(0.0, {untrusted}, o, {Station(211876540, {300.0, 1480.0}, {0.0, -5.0}, 6)});
  EXPECT_EQ(Count(by_ais, AlertKind::kCpaTcpa), 0);
  ASSERT_EQ(Count(by_ais, AlertKind::kAisCpaTcpa), 1);
  EXPECT_EQ(Find(by_ais, AlertKind::kAisCpaTcpa)->text,
            "Target 6 CPA 0.16 NM in 4.9 min NORDIC TRADER");

  // Fused before any alarm with a trusted camera CPA: the camera target's own alarm, none for
  // the station.
  TargetAlerts second;
  const auto own =
      second.Evaluate(0.0, {camera}, o, {Station(211876540, {300.0, 1480.0}, {0.0, -5.0}, 6)});
  EXPECT_EQ(Count(own, AlertKind::kCpaTcpa), 1);
  EXPECT_EQ(Count(own, AlertKind::kAisCpaTcpa), 0);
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
    alerts.Evaluate(time, {t}, o);
  }
  t.state = TrackState::kLost;
  t.time_s = 13.0;
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {t}, o), AlertKind::kLostTarget), 1);

  TargetAlerts brief;  // tracked 3 s only, then lost: glitter, not a ship
  Target g = Moving(3, {0.0, 1000.0}, {0.0, -1.0});
  for (double time = 0.0; time <= 3.0; time += 1.0) {
    g.time_s = time;
    brief.Evaluate(time, {g}, o);
  }
  g.state = TrackState::kLost;
  g.time_s = 4.0;
  EXPECT_EQ(Count(brief.Evaluate(0.0, {g}, o), AlertKind::kLostTarget), 0);
}

TEST(TargetAlerts, SuppressedTargetRaisesNothingUntilItsNumberIsFree) {
  TargetAlertOptions o;
  TargetAlerts alerts;
  const Target t = Moving(4, {300.0, 1500.0}, {0.0, -5.0});
  alerts.Suppress(4, true);
  EXPECT_TRUE(alerts.Evaluate(0.0, {t}, o).empty());
  EXPECT_TRUE(alerts.suppressed(4));
  alerts.Evaluate(0.0, {}, o);  // target dropped: the suppression goes with it
  EXPECT_FALSE(alerts.suppressed(4));
  EXPECT_EQ(Count(alerts.Evaluate(0.0, {t}, o), AlertKind::kCpaTcpa), 1);
}

}  // namespace
}  // namespace lookout
