// HullCentre: the hull's centre from a reference point fixed near one end of the hull, by the
// extent across the line of sight, then along the hull once its direction is known.
#include "core/track/hull_centre.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d Unit(double deg) {
  return {std::sin(deg * kPi / 180.0), std::cos(deg * kPi / 180.0)};
}

// A 110 m ship 1500 m dead ahead heading `course_deg`, the reference point on its stern
// superstructure 45 m aft of the centre: the centre's offset across the line of sight, as
// the grouped extent shows it.
struct Ship {
  double course_deg;
  Eigen::Vector2d centre{0.0, 1500.0};
  Eigen::Vector2d Reference() const { return centre - 45.0 * Unit(course_deg); }
  double AcrossM() const {
    const Eigen::Vector2d along = Reference().normalized();
    return (centre - Reference()).dot(Eigen::Vector2d(along.y(), -along.x()));
  }
};

TEST(HullCentre, AcrossTheLineOfSightBeforeTheCourseIsKnown) {
  HullCentre hull;
  const Ship ship{60.0};
  EXPECT_EQ(hull.Offset(ship.Reference(), std::nullopt), Eigen::Vector2d::Zero());
  for (int f = 0; f < 50; ++f) hull.MeasureAcross(ship.AcrossM());
  const Eigen::Vector2d at = ship.Reference() + hull.Offset(ship.Reference(), std::nullopt);
  const Eigen::Vector2d error = at - ship.centre;
  EXPECT_NEAR(error.x(), 0.0, 1.5);  // across: taken out
  // Along the line of sight the ship's end-to-centre part (45 m cos 60 deg) stays.
  EXPECT_NEAR(error.y(), -22.5, 1.5);
  EXPECT_FALSE(hull.along_hull_m());
}

TEST(HullCentre, AlongTheHullOnceTheCourseIsKnownAndHeldEndOn) {
  HullCentre hull;
  Ship ship{60.0};
  for (int f = 0; f < 100; ++f) {
    hull.MeasureAcross(ship.AcrossM());
    hull.LearnAlongHull(ship.Reference(), Unit(ship.course_deg));
  }
  ASSERT_TRUE(hull.along_hull_m());
  EXPECT_NEAR(*hull.along_hull_m(), 45.0, 0.5);
  Eigen::Vector2d at = ship.Reference() + hull.Offset(ship.Reference(), Unit(ship.course_deg));
  EXPECT_LT((at - ship.centre).norm(), 1.0);
  // Turned bow-on: the extent says nothing about the length any more; the place is held.
  ship.course_deg = 185.0;
  for (int f = 0; f < 100; ++f) {
    hull.MeasureAcross(ship.AcrossM());
    hull.LearnAlongHull(ship.Reference(), Unit(ship.course_deg));
  }
  EXPECT_NEAR(*hull.along_hull_m(), 45.0, 0.5);
  at = ship.Reference() + hull.Offset(ship.Reference(), Unit(ship.course_deg));
  EXPECT_LT((at - ship.centre).norm(), 1.0);
}

TEST(HullCentre, TheLineOfSightPartComesInGradually) {
  HullCentre hull;
  const Ship ship{60.0};
  for (int f = 0; f < 50; ++f) hull.MeasureAcross(ship.AcrossM());
  const Eigen::Vector2d before = hull.Offset(ship.Reference(), std::nullopt);
  hull.LearnAlongHull(ship.Reference(), Unit(ship.course_deg));
  const Eigen::Vector2d after = hull.Offset(ship.Reference(), Unit(ship.course_deg));
  EXPECT_LT((after - before).norm(), 2.0);  // of the 22.5 m along the line of sight
}

TEST(HullCentre, NonsenseIsIgnored) {
  HullCentre hull;
  hull.MeasureAcross(std::nan(""));
  hull.LearnAlongHull({0.0, 1500.0}, Unit(90.0));  // no extent yet
  EXPECT_FALSE(hull.along_hull_m());
  hull.MeasureAcross(1e6);  // clamped
  EXPECT_LE(hull.Offset({0.0, 1500.0}, std::nullopt).norm(), 250.0 + 1e-9);
}

}  // namespace
}  // namespace lookout
