#include "core/nav/geodesy.h"

#include "core/util/check.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(Geodesy, OneMinuteOfLatitudeIsAboutANauticalMile) {
  // The WGS84 meridian arc of 1' at 45 deg is 1852.2 m (1' at the equator 1842.9 m, at the
  // pole 1861.6 m).
  const RangeBearing rb = RangeBearingTo({44.0 + 59.5 / 60.0, 7.0}, {45.0 + 0.5 / 60.0, 7.0});
  EXPECT_NEAR(rb.range_m, 1852.2, 0.5);
  EXPECT_NEAR(rb.bearing_deg, 0.0, 1e-9);
  EXPECT_NEAR(RangeBearingTo({0.0, 0.0}, {1.0 / 60.0, 0.0}).range_m, 1842.9, 0.5);
}

TEST(Geodesy, PositionAtInvertsRangeBearing) {
  const LatLon own{54.32, 10.15};
  for (double bearing : {0.0, 37.0, 90.0, 181.0, 300.0}) {
    const LatLon target = PositionAt(own, 1500.0, bearing);
    const RangeBearing rb = RangeBearingTo(own, target);
    EXPECT_NEAR(rb.range_m, 1500.0, 1e-6);
    EXPECT_NEAR(std::remainder(rb.bearing_deg - bearing, 360.0), 0.0, 1e-9);
  }
  // Across the antimeridian.
  const LatLon east = PositionAt({0.0, 179.999}, 1000.0, 90.0);
  EXPECT_LT(east.lon_deg, -179.99);
}

TEST(Geodesy, WorldFrameRoundTripAndAxes) {
  const LatLon own{54.32, 10.15};
  const double heading = 30.0;
  // A point dead ahead lies on +Z, one on the starboard beam on +X.
  const Eigen::Vector2d ahead = WorldFromLatLon(own, heading, PositionAt(own, 1000.0, 30.0));
  EXPECT_NEAR(ahead.x(), 0.0, 1e-6);
  EXPECT_NEAR(ahead.y(), 1000.0, 1e-6);
  const Eigen::Vector2d beam = WorldFromLatLon(own, heading, PositionAt(own, 500.0, 120.0));
  EXPECT_NEAR(beam.x(), 500.0, 1e-6);
  EXPECT_NEAR(beam.y(), 0.0, 1e-6);
  const Eigen::Vector2d xz(-700.0, 1200.0);
  const Eigen::Vector2d back = WorldFromLatLon(own, heading, LatLonFromWorld(own, heading, xz));
  EXPECT_NEAR((back - xz).norm(), 0.0, 1e-6);
}

TEST(Geodesy, TangentPlaneAgreesWithGeodesicsNearItsOrigin) {
  const LocalTangentPlane plane({54.32, 10.15});
  const Eigen::Vector2d p(1200.0, -3400.0), q(-2500.0, 800.0);
  const LatLon a = plane.ToLatLon(p), b = plane.ToLatLon(q);
  EXPECT_NEAR((plane.EastNorthM(a) - p).norm(), 0.0, 0.005);
  const RangeBearing rb = RangeBearingTo(a, b);
  EXPECT_NEAR(rb.range_m, (q - p).norm(), 0.02);
  const double plane_bearing = std::atan2(q.x() - p.x(), q.y() - p.y()) * 180.0 / M_PI;
  // Within 0.05 deg: the meridian at `a` converges on the origin's.
  EXPECT_NEAR(std::remainder(rb.bearing_deg - plane_bearing, 360.0), 0.0, 0.05);
}

TEST(Geodesy, PositionsOffTheGlobeThrow) {
  EXPECT_THROW(RangeBearingTo({95.0, 0.0}, {0.0, 0.0}), Error);
  EXPECT_THROW(PositionAt({0.0, 0.0}, -1.0, 0.0), Error);
  EXPECT_THROW(LocalTangentPlane({0.0, 200.0}), Error);
}

}  // namespace
}  // namespace lookout
