// Camera-AIS association: the gate from the error model, hysteresis, one-to-one pairs, and two
// AIS ships 200 m apart on near bearings never swapped.
#include "core/fusion/ais_association.h"

#include "core/fusion/association_gate.h"
#include "core/util/units.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A camera target at `xz` whose track has these s.d. along and across the line of sight; its
// vector not settled unless given.
Target CameraTarget(int id, const Eigen::Vector2d& xz, double range_sd_m, double cross_sd_m) {
  Target t;
  t.id = id;
  t.state = TrackState::kTracking;
  t.xz_m = xz;
  t.range_m = xz.norm();
  t.bearing_deg = std::fmod(std::atan2(xz.x(), xz.y()) * 180.0 / M_PI + 360.0, 360.0);
  t.range_sd_m = range_sd_m;
  const Eigen::Vector2d along = xz.normalized(), across(along.y(), -along.x());
  t.covariance.setZero();
  t.covariance.topLeftCorner<2, 2>() = range_sd_m * range_sd_m * along * along.transpose() +
                                       cross_sd_m * cross_sd_m * across * across.transpose();
  t.covariance.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * 0.25;
  t.true_motion_valid = true;
  t.course_deg = t.speed_kn = kNan;
  t.course_sd_deg = t.speed_sd_kn = kNan;
  return t;
}

void SetVector(Target* t, double course_deg, double speed_kn) {
  t->course_deg = course_deg;
  t->speed_kn = speed_kn;
  t->course_sd_deg = 2.0;
  t->speed_sd_kn = 0.3;
}

AisContact Contact(uint32_t mmsi, const Eigen::Vector2d& xz, double course_deg = 0.0,
                   double speed_kn = 0.0) {
  AisContact c;
  c.mmsi = mmsi;
  c.name = "SHIP " + std::to_string(mmsi % 100);
  c.placed = true;
  c.xz_m = xz;
  c.range_m = xz.norm();
  c.bearing_deg = std::fmod(std::atan2(xz.x(), xz.y()) * 180.0 / M_PI + 360.0, 360.0);
  c.length_m = 100.0;
  c.course_deg = course_deg;
  c.speed_kn = speed_kn;
  const double a = course_deg * M_PI / 180.0;
  c.velocity_mps = speed_kn * kKnotMps * Eigen::Vector2d(std::sin(a), std::cos(a));
  return c;
}

const TargetIdentity& IdentityOf(const FusionResult& r, int id) {
  for (const TargetIdentity& i : r.identities) {
    if (i.target_id == id) return i;
  }
  throw std::runtime_error("no identity");
}

TEST(GateTargetContact, WidensWithTheTracksRangeError) {
  FusionOptions o;
  o.range_bias_share = 0.0;
  const AisContact c = Contact(1, {0.0, 2000.0});
  // 150 m farther than AIS says: within a track of 80 m range s.d., not within one of 10 m.
  const GateResult loose = GateTargetContact(CameraTarget(1, {0.0, 2150.0}, 80.0, 5.0), c, o);
  const GateResult tight = GateTargetContact(CameraTarget(1, {0.0, 2150.0}, 10.0, 5.0), c, o);
  EXPECT_TRUE(loose.in_gate) << loose.position_d2;
  EXPECT_FALSE(tight.in_gate) << tight.position_d2;
  EXPECT_NEAR(loose.range_residual_pct, 7.5, 1e-9);
  // Across the line of sight the heading error counts, with half a hull: 6 deg off at 2 km
  // (210 m) is beyond the gate of a 1 deg s.d. gyro (47 m s.d. across), inside that of a 3 deg
  // one (109 m).
  const double six_deg = 6.0 * M_PI / 180.0;
  const Eigen::Vector2d off = 2000.0 * Eigen::Vector2d(std::sin(six_deg), std::cos(six_deg));
  EXPECT_FALSE(GateTargetContact(CameraTarget(1, off, 10.0, 5.0), c, o).in_gate);
  o.heading_sd_deg = 3.0;
  EXPECT_TRUE(GateTargetContact(CameraTarget(1, off, 10.0, 5.0), c, o).in_gate);
}

TEST(GateTargetContact, SettledVectorMustAgree) {
  const FusionOptions o;
  const AisContact c = Contact(1, {0.0, 1500.0}, 90.0, 12.0);
  Target t = CameraTarget(1, {0.0, 1510.0}, 30.0, 5.0);
  EXPECT_TRUE(GateTargetContact(t, c, o).in_gate);  // not settled: position only
  SetVector(&t, 92.0, 12.3);
  const GateResult same = GateTargetContact(t, c, o);
  EXPECT_TRUE(same.vector_compared);
  EXPECT_TRUE(same.in_gate) << same.velocity_d2;
  SetVector(&t, 270.0, 12.0);  // the other way
  EXPECT_FALSE(GateTargetContact(t, c, o).in_gate);
}

TEST(AisAssociator, AssociatesAfterAFewSecondsDissociatesAfterSeveral) {
  FusionOptions o;  // 3 s to associate, 10 s to dissociate
  AisAssociator fusion;
  const AisContact c = Contact(211000001, {100.0, 1500.0});
  const Target on = CameraTarget(7, {105.0, 1520.0}, 40.0, 5.0);
  double t = 0.0;
  for (; t < 2.95; t += 0.1) {
    const TargetIdentity pairing = IdentityOf(fusion.Update(t, {on}, {c}, o), 7);
    EXPECT_EQ(pairing.source, TargetSource::kCamera) << t;
    EXPECT_EQ(pairing.candidate_mmsi, 211000001u) << t;  // "pairing", not "no AIS"
  }
  const FusionResult fused = fusion.Update(3.0, {on}, {c}, o);
  const TargetIdentity& id = IdentityOf(fused, 7);
  EXPECT_EQ(id.source, TargetSource::kFused);
  EXPECT_EQ(id.candidate_mmsi, 0u);
  EXPECT_EQ(id.mmsi, 211000001u);
  EXPECT_EQ(id.name, "SHIP 1");
  EXPECT_EQ(fused.contacts.at(0).fused_target, 7);
  EXPECT_NEAR(id.range_residual_pct, 100.0 * (on.xz_m.norm() - c.range_m) / c.range_m, 1e-9);
  // Out of the gate (1 km off): kept for up to 10 s, then let go.
  Target away = on;
  away.xz_m = Eigen::Vector2d(105.0, 2500.0);
  for (t = 3.1; t < 12.95; t += 0.1) {
    EXPECT_EQ(IdentityOf(fusion.Update(t, {away}, {c}, o), 7).source, TargetSource::kFused) << t;
  }
  EXPECT_EQ(IdentityOf(fusion.Update(13.2, {away}, {c}, o), 7).source, TargetSource::kCamera);
  EXPECT_GT(fusion.residuals().range_pct.count, 0);
}

TEST(AisAssociator, LostContactOrNewTargetLetsGoAtOnce) {
  FusionOptions o;
  o.associate_after_s = 0.0;
  AisAssociator fusion;
  AisContact c = Contact(211000001, {0.0, 1500.0});
  Target on = CameraTarget(3, {0.0, 1500.0}, 40.0, 5.0);
  EXPECT_EQ(IdentityOf(fusion.Update(0.0, {on}, {c}, o), 3).source, TargetSource::kFused);
  c.lost = true;
  EXPECT_EQ(IdentityOf(fusion.Update(0.1, {on}, {c}, o), 3).source, TargetSource::kCamera);
  c.lost = false;
  EXPECT_EQ(IdentityOf(fusion.Update(0.2, {on}, {c}, o), 3).source, TargetSource::kFused);
  o.associate_after_s = 3.0;
  on.first_seen_s = 0.3;  // number 3 now carries another target
  EXPECT_EQ(IdentityOf(fusion.Update(0.3, {on}, {c}, o), 3).source, TargetSource::kCamera);
}

TEST(AisAssociator, AcquiringTargetsAreNotAssociated) {
  FusionOptions o;
  o.associate_after_s = 0.0;
  AisAssociator fusion;
  Target t = CameraTarget(1, {0.0, 1000.0}, 30.0, 5.0);
  t.state = TrackState::kAcquiring;
  EXPECT_EQ(IdentityOf(fusion.Update(0.0, {t}, {Contact(5, {0.0, 1000.0})}, o), 1).source,
            TargetSource::kCamera);
}

TEST(AisAssociator, OneContactOneTarget) {
  FusionOptions o;
  o.associate_after_s = 1.0;
  AisAssociator fusion;
  const AisContact c = Contact(211000001, {0.0, 1500.0});
  // Two camera targets in its gate (a ship split in two, say): only the nearer gets it.
  const Target near = CameraTarget(1, {0.0, 1510.0}, 50.0, 10.0);
  const Target far = CameraTarget(2, {20.0, 1580.0}, 50.0, 10.0);
  FusionResult r;
  for (double t = 0.0; t < 5.0; t += 0.1) r = fusion.Update(t, {near, far}, {c}, o);
  EXPECT_EQ(IdentityOf(r, 1).mmsi, 211000001u);
  EXPECT_EQ(IdentityOf(r, 2).source, TargetSource::kCamera);
  EXPECT_EQ(r.contacts[0].fused_target, 1);
}

// A camera target between two AIS ships (the tracker merged two ships moving as one) is
// ambiguous: never newly associated with either, and an association held lets go at once when
// the target lies nearer the other ship.
TEST(AisAssociator, TargetBetweenTwoContactsIsAmbiguous) {
  FusionOptions o;
  o.associate_after_s = 0.5;
  AisAssociator fusion;
  const AisContact a = Contact(211000001, {0.0, 1400.0});
  const AisContact b = Contact(211000002, {0.0, 1600.0});
  Target on_b = CameraTarget(1, {0.0, 1600.0}, 30.0, 5.0);
  FusionResult r;
  for (double t = 0.0; t < 2.0; t += 0.1) r = fusion.Update(t, {on_b}, {a, b}, o);
  ASSERT_EQ(IdentityOf(r, 1).mmsi, 211000002u);
  Target merged = on_b;
  merged.xz_m = Eigen::Vector2d(0.0, 1490.0);  // nearer a (90 m) than b (110 m)
  merged.covariance.topLeftCorner<2, 2>() *= 4.0;
  for (double t = 2.0; t < 6.0; t += 0.1) {
    r = fusion.Update(t, {merged}, {a, b}, o);
    EXPECT_EQ(IdentityOf(r, 1).source, TargetSource::kCamera) << t;
    EXPECT_TRUE(IdentityOf(r, 1).ambiguous) << t;
  }
}

// Two AIS ships 200 m apart in range on bearings a degree apart, at 1.5 km, moving together;
// the camera's ranges scatter by 30 m a frame, unfiltered, as the track states its range s.d.
// (the gate's premise: a track's errors within its covariance). The ships' pairs never swap,
// with both seen and with only one seen (the other hidden).
TEST(AisAssociator, TwoShips200mApartOnNearBearingsNeverSwapped) {
  const FusionOptions o;
  std::mt19937 rng(18);
  std::normal_distribution<double> noise(0.0, 30.0);
  const auto at = [](double range, double bearing_deg) {
    const double b = bearing_deg * M_PI / 180.0;
    return Eigen::Vector2d(range * std::sin(b), range * std::cos(b));
  };
  for (bool both : {true, false}) {
    AisAssociator fusion;
    int wrong = 0, right = 0, frames = 0;
    for (int f = 0; f < 1200; ++f) {
      const double t = 0.1 * f;
      const double drift = 3.0 * t;  // both closing at 3 m/s
      const AisContact a = Contact(211000001, at(1500.0 - drift, 10.0), 180.0, 6.0);
      const AisContact b = Contact(211000002, at(1700.0 - drift, 11.0), 180.0, 6.0);
      // Bearing noise before range noise, as gcc drew them (core/util/random_draws.h).
      const auto noisy = [&](double range, double bearing_deg) {
        const double bearing_noise = noise(rng);
        return at(range + noise(rng), bearing_deg + 0.05 * bearing_noise / 30.0);
      };
      std::vector<Target> targets = {CameraTarget(1, noisy(1500.0 - drift, 10.0), 30.0, 3.0)};
      if (both) targets.push_back(CameraTarget(2, noisy(1700.0 - drift, 11.0), 30.0, 3.0));
      const FusionResult r = fusion.Update(t, targets, {a, b}, o);
      for (const TargetIdentity& id : r.identities) {
        if (id.source != TargetSource::kFused) continue;
        const uint32_t truth = id.target_id == 1 ? 211000001u : 211000002u;
        if (id.mmsi != truth) ++wrong;
        if (id.mmsi == truth && t >= 5.0) ++right;
      }
      if (t >= 5.0) ++frames;
    }
    EXPECT_EQ(wrong, 0) << (both ? "both seen" : "one seen");
    // Associated 3 s in and kept: from 5 s on, at least 99 % of the frames of each seen ship.
    EXPECT_GE(right, 0.99 * frames * (both ? 2 : 1)) << (both ? "both seen" : "one seen");
  }
}

}  // namespace
}  // namespace lookout
