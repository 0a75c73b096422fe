#include "core/track/tracker.h"

#include "core/util/units.h"

#include <random>

#include "track_fixtures.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::kBaselineM;
using testing::kFocalPx;
using testing::ShipPoints;

// Own ship on a steady heading at `own_speed_kn` over ground (known: true vectors).
TrackerOutput Step(Tracker& tracker, const std::vector<MeasuredPoint>& points, double time_s,
                   double own_speed_kn = 0.0, const TrackerOptions& options = {}) {
  TrackerInput input;
  input.time_s = time_s;
  input.own_velocity_mps = Eigen::Vector2d(0.0, own_speed_kn * kKnotMps);
  input.points = &points;
  return tracker.Update(input, options);
}

TEST(Tracker, CrossingShipBecomesOneTargetWithItsMotion) {
  // A 100 m ship at 1200 m ahead crossing to starboard at 5 m/s (9.7 kn), own ship stopped.
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  int id = 0;
  for (int frame = 0; frame <= 600; ++frame) {
    const double t = 0.1 * frame;
    out = Step(tracker, ShipPoints(-150.0 + 5.0 * t, 1200.0, 100.0), t);
    // It appears once its clusters are confirmed (confirm_hits frames), then keeps its number.
    if (frame < TrackerOptions{}.confirm_hits - 1) continue;
    ASSERT_EQ(out.targets.size(), 1u) << "frame " << frame;
    if (id == 0) id = out.targets[0].id;
    ASSERT_EQ(out.targets[0].id, id) << "frame " << frame;
  }
  const Target& target = out.targets[0];
  EXPECT_EQ(target.state, TrackState::kTracking);
  EXPECT_NEAR(target.xz_m.x(), 150.0, 2.0);
  EXPECT_NEAR(target.xz_m.y(), 1200.0, 2.0);
  EXPECT_NEAR(target.velocity_rel_mps.x(), 5.0, 0.05);
  EXPECT_NEAR(target.velocity_rel_mps.y(), 0.0, 0.05);
  EXPECT_NEAR(target.speed_kn, 5.0 / kKnotMps, 0.1);
  EXPECT_NEAR(target.course_deg, 90.0, 0.5);
  EXPECT_NEAR(target.cpa_m, 1200.0, 5.0);  // passing ahead, moving across: CPA = its range ahead
  EXPECT_NEAR(target.tcpa_s, -30.0, 1.0);  // it was dead ahead 30 s ago
  EXPECT_NEAR(target.length_m, 100.0, 20.0);
  EXPECT_GT(target.confidence, 0.9);
  EXPECT_FALSE(target.trail.empty());
}

TEST(Tracker, TrueVectorAddsOwnSpeed) {
  // A small boat 800 m ahead keeping station beside us: relative speed 0, true course and
  // speed ours (000, 10 kn); CPA is its range, as it never comes closer.
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame <= 300; ++frame)
    out = Step(tracker, ShipPoints(100.0, 800.0, 20.0), 0.1 * frame, 10.0);
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_NEAR(out.targets[0].speed_kn, 10.0, 0.1);
  EXPECT_NEAR(std::remainder(out.targets[0].course_deg, 360.0), 0.0, 1.0);
  EXPECT_NEAR(out.targets[0].rel_speed_kn, 0.0, 0.1);
  EXPECT_NEAR(out.targets[0].cpa_m, std::hypot(100.0, 800.0), 2.0);
}

// A vector of the ground (east, north) as seen from a heading: world (x starboard, z ahead).
Eigen::Vector2d WorldFromGround(const Eigen::Vector2d& east_north, double heading_rad) {
  return {std::cos(heading_rad) * east_north.x() - std::sin(heading_rad) * east_north.y(),
          std::sin(heading_rad) * east_north.x() + std::cos(heading_rad) * east_north.y()};
}

// ShipPoints of a ship at world `xz`, its hull turned across the line of sight (broadside
// whatever its bearing).
std::vector<MeasuredPoint> BroadsidePoints(const Eigen::Vector2d& xz, double length_m) {
  std::vector<MeasuredPoint> points = ShipPoints(0.0, xz.norm(), length_m);
  const double bearing_rad = std::atan2(xz.x(), xz.y());
  std::vector<MeasuredPoint> turned;
  for (const MeasuredPoint& p : points) {
    const double c = std::cos(bearing_rad), s = std::sin(bearing_rad);
    const Eigen::Vector2d q(c * p.world_m.x() + s * p.world_m.z(),
                            -s * p.world_m.x() + c * p.world_m.z());
    turned.push_back(testing::PointAt(q.x(), p.height_m, q.y(), p.match.polarity));
  }
  return turned;
}

TEST(Tracker, TrueMotionWhileOwnShipTurns) {
  // Own ship at 10 kn holds north for 10 s, then turns to starboard at 3 deg/s for 20 s; a
  // 60 m ship 1500 m ahead crosses eastward at 12 kn. The scene turns about own ship: in the
  // world frame the target swings 60 deg to port, while over ground it goes straight on.
  constexpr double kOwnMps = 10.0 * kKnotMps, kRateRadS = 3.0 * M_PI / 180.0;
  constexpr double kTargetMps = 12.0 * kKnotMps;
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame <= 300; ++frame) {
    const double t = 0.1 * frame;
    const double turning_s = std::max(0.0, t - 10.0);
    const double heading = kRateRadS * turning_s;
    const double radius = kOwnMps / kRateRadS;
    const Eigen::Vector2d own(radius * (1.0 - std::cos(heading)),
                              kOwnMps * std::min(t, 10.0) + radius * std::sin(heading));
    const Eigen::Vector2d target(-300.0 + kTargetMps * t, 1500.0);
    const Eigen::Vector2d xz = WorldFromGround(target - own, heading);
    const std::vector<MeasuredPoint> points = BroadsidePoints(xz, 60.0);
    TrackerInput input;
    input.time_s = t;
    input.own_velocity_mps = Eigen::Vector2d(0.0, kOwnMps);  // COG is the heading here
    input.own_heading_deg = heading * 180.0 / M_PI;
    input.points = &points;
    out = tracker.Update(input, TrackerOptions{});
    if (t < 12.0) continue;
    ASSERT_EQ(out.targets.size(), 1u) << "t " << t;
    const Target& target_out = out.targets[0];
    ASSERT_TRUE(target_out.true_motion_valid);
    // Course over ground relative to the heading: 90 deg true less the heading.
    const double true_course = target_out.course_deg + heading * 180.0 / M_PI;
    EXPECT_NEAR(std::remainder(true_course - 90.0, 360.0), 0.0, 2.0) << "t " << t;
    EXPECT_NEAR(target_out.speed_kn, 12.0, 0.5) << "t " << t;
    EXPECT_NEAR((target_out.xz_m - xz).norm(), 0.0, 15.0) << "t " << t;
  }
  // At the end of the turn, settled: a degree and a fifth of a knot.
  const Target& target_out = out.targets[0];
  EXPECT_NEAR(std::remainder(target_out.course_deg + 60.0 - 90.0, 360.0), 0.0, 1.0);
  EXPECT_NEAR(target_out.speed_kn, 12.0, 0.2);
}

TEST(Tracker, WithoutOwnShipDataMotionIsRelative) {
  // The boat keeping station beside us, own velocity unknown: nothing is true, and the "true"
  // figures are the relative ones (as if we lay stopped).
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame <= 300; ++frame) {
    const std::vector<MeasuredPoint> points = ShipPoints(100.0, 800.0, 20.0);
    TrackerInput input;
    input.time_s = 0.1 * frame;
    input.points = &points;
    out = tracker.Update(input, TrackerOptions{});
  }
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_FALSE(out.targets[0].true_motion_valid);
  EXPECT_NEAR(out.targets[0].speed_kn, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(out.targets[0].speed_kn, out.targets[0].rel_speed_kn);
}

TEST(Tracker, OwnVelocityArrivingLaterTurnsRelativeIntoTrueMotion) {
  // Own velocity (10 kn ahead) known only from 20 s on: the target keeps station beside us, so
  // from then its true motion is ours, at once.
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame <= 300; ++frame) {
    const std::vector<MeasuredPoint> points = ShipPoints(100.0, 800.0, 20.0);
    TrackerInput input;
    input.time_s = 0.1 * frame;
    if (frame >= 200) input.own_velocity_mps = Eigen::Vector2d(0.0, 10.0 * kKnotMps);
    input.points = &points;
    out = tracker.Update(input, TrackerOptions{});
    if (frame == 201) {
      ASSERT_EQ(out.targets.size(), 1u);
      EXPECT_TRUE(out.targets[0].true_motion_valid);
      EXPECT_NEAR(out.targets[0].speed_kn, 10.0, 0.1);
      EXPECT_NEAR(out.targets[0].rel_speed_kn, 0.0, 0.1);
    }
  }
  EXPECT_NEAR(out.targets[0].speed_kn, 10.0, 0.1);
  EXPECT_NEAR(std::remainder(out.targets[0].course_deg, 360.0), 0.0, 1.0);
}

TEST(Tracker, GlitterThatNeverRepeatsMakesNoTarget) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-600.0, 600.0), z(400.0, 3000.0);
  Tracker tracker(kFocalPx, kBaselineM);
  for (int frame = 0; frame < 300; ++frame) {
    std::vector<MeasuredPoint> glints;
    for (int i = 0; i < 20; ++i) {
      const double gx = x(rng), gz = z(rng);
      glints.push_back(testing::PointAt(gx, 2.0, gz, 1));
      glints.push_back(testing::PointAt(gx + 0.3, 2.5, gz, 1));
    }
    const TrackerOutput out = Step(tracker, glints, 0.1 * frame);
    ASSERT_TRUE(out.targets.empty())
        << "frame " << frame << ": target at " << out.targets[0].range_m << " m, "
        << out.targets[0].bearing_deg << " deg";
  }
}

TEST(Tracker, LostThenDroppedAndTheNumberIsNotReusedAtOnce) {
  TrackerOptions options;
  options.lost_after_s = 2.0;
  options.drop_after_s = 5.0;
  Tracker tracker(kFocalPx, kBaselineM);
  double t = 0.0;
  int first = 0;
  for (; t < 10.0; t += 0.1) {
    const TrackerOutput out = Step(tracker, ShipPoints(0.0, 1000.0, 60.0), t, 0.0, options);
    if (!out.targets.empty()) first = out.targets[0].id;
  }
  ASSERT_GT(first, 0);
  TrackerOutput out = Step(tracker, {}, t + 1.0, 0.0, options);
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_EQ(out.targets[0].state, TrackState::kTracking);  // coasting, not yet lost
  out = Step(tracker, {}, t + 3.0, 0.0, options);
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_EQ(out.targets[0].state, TrackState::kLost);
  EXPECT_NEAR(out.targets[0].xz_m.y(), 1000.0, 5.0);  // with its last position
  out = Step(tracker, {}, t + 7.5, 0.0, options);
  EXPECT_TRUE(out.targets.empty());
  // A new ship gets the next number, not the one just freed.
  int second = 0;
  for (double s = t + 8.0; s < t + 12.0; s += 0.1) {
    out = Step(tracker, ShipPoints(300.0, 2000.0, 80.0), s, 0.0, options);
    if (!out.targets.empty()) second = out.targets[0].id;
  }
  EXPECT_EQ(second, first + 1);
}

TEST(Tracker, ShipsAtDifferentRangesOnOneBearingStayApart) {
  // Two ships overlapping in bearing, 700 m apart in range: two targets.
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame < 50; ++frame) {
    std::vector<MeasuredPoint> points = ShipPoints(0.0, 1000.0, 80.0);
    const auto far = ShipPoints(30.0, 1700.0, 150.0);
    points.insert(points.end(), far.begin(), far.end());
    out = Step(tracker, points, 0.1 * frame);
  }
  ASSERT_EQ(out.targets.size(), 2u);
  const double r0 = out.targets[0].range_m, r1 = out.targets[1].range_m;
  EXPECT_NEAR(std::min(r0, r1), 1000.0, 5.0);
  EXPECT_NEAR(std::max(r0, r1), 1700.0, 8.0);
}

// Issue 20: a 360 m hull at 2 km whose middle shows no edges (a tanker's flat deck): only its
// bow and its stern are seen, 300 m apart. It is one target from the moment it is confirmed,
// centred between them; never two.
TEST(Tracker, LongHullSeenOnlyAtItsEndsIsOneTarget) {
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  int id = 0;
  for (int frame = 0; frame <= 100; ++frame) {
    const double t = 0.1 * frame, x = -100.0 + 5.0 * t;
    std::vector<MeasuredPoint> points = ShipPoints(x - 150.0, 2000.0, 60.0);
    const auto stern = ShipPoints(x + 150.0, 2000.0, 60.0);
    points.insert(points.end(), stern.begin(), stern.end());
    out = Step(tracker, points, t);
    int tracking = 0;
    for (const Target& target : out.targets) {
      if (target.state == TrackState::kAcquiring) continue;
      ++tracking;
      if (id == 0) id = target.id;
      EXPECT_EQ(target.id, id) << "frame " << frame;
      EXPECT_NEAR(target.xz_m.x(), x, 40.0) << "frame " << frame;
    }
    EXPECT_LE(tracking, 1) << "frame " << frame;
  }
  EXPECT_NE(id, 0);
}

// Issue 20: two ships at 2 km 185 m apart in range, side by side in the image (a gap of 60 m
// between them, together 340 m wide: one hull's size), on one course at one speed, so their
// separation is as steady as one hull's: two targets, as no hull broadside puts its ends that
// far apart in range. (Wholly overlapping in bearing their points form the same clusters,
// 0.35 px apart in disparity: ClusterOptions, not the grouping, decides that case.)
TEST(Tracker, ShipsSideBySideInTheImageButApartInRangeStayTwo) {
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame <= 60; ++frame) {
    const double t = 0.1 * frame, x = -50.0 + 4.0 * t;
    std::vector<MeasuredPoint> points = ShipPoints(x, 1900.0, 140.0);
    const auto far = ShipPoints((x + 200.0) * 2085.0 / 1900.0, 2085.0, 140.0);
    points.insert(points.end(), far.begin(), far.end());
    out = Step(tracker, points, t);
  }
  ASSERT_EQ(out.targets.size(), 2u);
  const double r0 = out.targets[0].range_m, r1 = out.targets[1].range_m;
  EXPECT_NEAR(std::min(r0, r1), 1900.0, 30.0);
  EXPECT_NEAR(std::max(r0, r1), 2085.0, 30.0);
}

TEST(Tracker, AcquiringUntilConfirmedWithNoMotionFigures) {
  TrackerOptions options;
  options.confirm_s = 2.0;
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame < 10; ++frame)
    out = Step(tracker, ShipPoints(0.0, 800.0, 40.0), 0.1 * frame, 0.0, options);
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_EQ(out.targets[0].state, TrackState::kAcquiring);
  EXPECT_TRUE(std::isnan(out.targets[0].course_deg));
  EXPECT_TRUE(std::isnan(out.targets[0].cpa_m));
  for (int frame = 10; frame < 30; ++frame)
    out = Step(tracker, ShipPoints(0.0, 800.0, 40.0), 0.1 * frame, 0.0, options);
  EXPECT_EQ(out.targets[0].state, TrackState::kTracking);
  EXPECT_TRUE(std::isfinite(out.targets[0].cpa_m));
}

TEST(Tracker, ManualTargetFollowsItsMeasurementsAndCancels) {
  Tracker tracker(kFocalPx, kBaselineM);
  const int id = tracker.StartManualTarget(0.0, Eigen::Vector2d(-200.0, 900.0));
  ASSERT_GT(id, 0);
  TrackerOutput out;
  for (int frame = 1; frame <= 200; ++frame) {
    const double t = 0.1 * frame;
    std::vector<ManualMeasurement> manual(1);
    manual[0].id = id;
    manual[0].found = true;
    manual[0].xz_m = Eigen::Vector2d(-200.0 + 3.0 * t, 900.0 - 2.0 * t);
    std::vector<MeasuredPoint> none;
    TrackerInput input;
    input.time_s = t;
    input.points = &none;
    input.manual = &manual;
    out = tracker.Update(input, TrackerOptions{});
  }
  ASSERT_EQ(out.targets.size(), 1u);
  EXPECT_EQ(out.targets[0].origin, TargetOrigin::kManual);
  EXPECT_EQ(out.targets[0].state, TrackState::kTracking);
  EXPECT_NEAR(out.targets[0].velocity_rel_mps.x(), 3.0, 0.1);
  EXPECT_NEAR(out.targets[0].velocity_rel_mps.y(), -2.0, 0.1);
  tracker.Cancel(id);
  EXPECT_TRUE(tracker.targets().empty());
}

TEST(Tracker, CancelledTargetIsNotReacquiredFromTheSameClusters) {
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOutput out;
  for (int frame = 0; frame < 30; ++frame)
    out = Step(tracker, ShipPoints(0.0, 1000.0, 50.0), 0.1 * frame);
  ASSERT_EQ(out.targets.size(), 1u);
  tracker.CancelAll();
  for (int frame = 30; frame < 60; ++frame)
    out = Step(tracker, ShipPoints(0.0, 1000.0, 50.0), 0.1 * frame);
  EXPECT_TRUE(out.targets.empty());
}

TEST(TrackerOptions, CheckNamesTheBadField) {
  TrackerOptions options;
  options.confirm_hits = 0;
  try {
    options.Check();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("confirm_hits"), std::string::npos);
  }
  options = TrackerOptions{};
  options.cluster.max_du_px = -1;
  EXPECT_THROW(options.Check(), std::exception);
}

}  // namespace
}  // namespace lookout

namespace lookout {
namespace {

// The demo's worst case for the tracker: the whole frame's disparity jitters together
// (camera vibration, ~0.15 px), and each frame sees a random part of the ship's edges.
TEST(Tracker, VelocityUnbiasedUnderCommonJitterAndChangingEdges) {
  std::mt19937 rng(5);
  std::normal_distribution<double> jitter(0.0, 0.15);
  std::bernoulli_distribution seen(0.6);
  Tracker tracker(kFocalPx, kBaselineM);
  const Eigen::Vector2d start(-450.0, 1500.0), velocity(7.2, -6.2);
  TrackerOutput out;
  for (int frame = 0; frame <= 600; ++frame) {
    const double t = 0.1 * frame;
    const Eigen::Vector2d at = start + t * velocity;
    const double shift = jitter(rng);
    std::vector<MeasuredPoint> points;
    for (MeasuredPoint p : ShipPoints(at.x(), at.y(), 120.0)) {
      if (!seen(rng)) continue;
      // Disparity shifted: the point moves along its line of sight.
      const double d = p.match.disparity_px;
      p.match.disparity_px = static_cast<float>(d + shift);
      p.world_m *= d / (d + shift);
      points.push_back(p);
    }
    out = Step(tracker, points, t, 12.0);
  }
  ASSERT_EQ(out.targets.size(), 1u);
  const Target& target = out.targets[0];
  EXPECT_NEAR(target.velocity_rel_mps.x(), velocity.x(), 0.3);
  EXPECT_NEAR(target.velocity_rel_mps.y(), velocity.y(), 0.3);
  EXPECT_NEAR((target.xz_m - (start + 60.0 * velocity)).norm(), 0.0, 25.0);
}

}  // namespace
}  // namespace lookout
