// AIS stations into own ship's world frame: position, hull centre, velocity, CPA/TCPA.
#include "core/fusion/ais_contact.h"

#include "core/nav/geodesy.h"
#include "core/track/encounter.h"
#include "core/util/units.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

const LatLon kOwn{54.52, 10.42};
constexpr double kHeading = 40.0;

AisTarget Station(double range_m, double relative_bearing_deg, double cog_true_deg, double sog_kn) {
  AisTarget t;
  t.mmsi = 211000001;
  t.name = "BALTIC STAR";
  t.position = PositionAt(kOwn, range_m, kHeading + relative_bearing_deg);
  t.cog_deg = cog_true_deg;
  t.sog_kn = sog_kn;
  return t;
}

TEST(PlaceAisContacts, WorldPositionVelocityAndCpaFromOwnShip) {
  AisOwnShip own{kOwn, kHeading, Eigen::Vector2d(0.0, 6.0)};
  // 1000 m off at 30 deg on the starboard bow, steaming east (90 deg true: 50 deg relative).
  const AisContact c = PlaceAisContacts({Station(1000.0, 30.0, 90.0, 10.0)}, own).at(0);
  ASSERT_TRUE(c.placed);
  EXPECT_NEAR(c.xz_m.x(), 1000.0 * std::sin(M_PI / 6), 0.01);
  EXPECT_NEAR(c.xz_m.y(), 1000.0 * std::cos(M_PI / 6), 0.01);
  EXPECT_NEAR(c.range_m, 1000.0, 0.01);
  EXPECT_NEAR(c.bearing_deg, 30.0, 1e-4);
  EXPECT_NEAR(c.course_deg, 50.0, 1e-9);
  EXPECT_NEAR(c.velocity_mps.norm(), 10.0 * kKnotMps, 1e-9);
  EXPECT_NEAR(c.velocity_rel_mps.y(), c.velocity_mps.y() - 6.0, 1e-12);
  const Encounter e = ComputeEncounter(c.xz_m, c.velocity_rel_mps);
  EXPECT_DOUBLE_EQ(c.cpa_m, e.cpa_m);
  EXPECT_DOUBLE_EQ(c.tcpa_s, e.tcpa_s);
  EXPECT_EQ(c.name, "BALTIC STAR");
  EXPECT_EQ(c.fused_target, 0);
}

TEST(PlaceAisContacts, HullCentreFromTheReferencePoint) {
  AisOwnShip own{kOwn, kHeading, std::nullopt};
  AisTarget t = Station(1000.0, 0.0, kHeading, 10.0);  // dead ahead, on our course
  t.heading_deg = kHeading;
  // Antenna 100 m from the bow, 20 m from the stern, 4 m from port, 16 m from starboard: the
  // middle lies 40 m ahead of it and 6 m to starboard.
  t.dimensions = AisDimensions{100, 20, 4, 16};
  const AisContact c = PlaceAisContacts({t}, own).at(0);
  EXPECT_NEAR(c.xz_m.y(), 1040.0, 0.01);
  EXPECT_NEAR(c.xz_m.x(), 6.0, 0.01);
  EXPECT_DOUBLE_EQ(c.length_m, 120.0);
  EXPECT_TRUE(std::isnan(c.cpa_m));  // no own velocity
}

TEST(PlaceAisContacts, WithoutOwnHeadingOnlyGeographic) {
  const AisContact c =
      PlaceAisContacts({Station(1000.0, 0.0, 90.0, 10.0)}, AisOwnShip{kOwn, std::nullopt, {}})
          .at(0);
  EXPECT_FALSE(c.placed);
  EXPECT_TRUE(std::isnan(c.range_m));
  EXPECT_DOUBLE_EQ(c.course_true_deg, 90.0);
  EXPECT_DOUBLE_EQ(c.speed_kn, 10.0);
}

}  // namespace
}  // namespace lookout
