// The AIS picture: dead reckoning, IEC 62388 lost times, own ship ignored, bad fields counted.
#include "core/nav/ais_targets.h"

#include "core/nav/geodesy.h"
#include "core/util/units.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace lookout {
namespace {

const LatLon kKiel{54.52, 10.42};

AisMessage Position(uint32_t mmsi, LatLon at, double sog_kn, double cog_deg, bool class_b = false) {
  AisMessage m;
  m.type = class_b ? 18 : 1;
  m.mmsi = mmsi;
  AisPositionReport& p = m.position.emplace();
  p.class_b = class_b;
  if (!class_b) p.nav_status = 0;
  p.position = at;
  p.sog_kn = sog_kn;
  p.cog_deg = cog_deg;
  p.heading_deg = std::round(cog_deg);
  return m;
}

TEST(AisTargetTable, DeadReckonsAlongCogAtSog) {
  AisTargetTable table;
  ASSERT_TRUE(table.Add(Position(211000001, kKiel, 10.0, 90.0), 5.0));
  const std::vector<AisTarget> at = table.At(41.0);  // 36 s later
  ASSERT_EQ(at.size(), 1u);
  EXPECT_DOUBLE_EQ(at[0].age_s, 36.0);
  const RangeBearing run = RangeBearingTo(kKiel, at[0].position);
  EXPECT_NEAR(run.range_m, 10.0 * kKnotMps * 36.0, 0.01);
  EXPECT_NEAR(run.bearing_deg, 90.0, 0.01);
  // The reported position stays as it came.
  EXPECT_DOUBLE_EQ(at[0].reported_position.lat_deg, kKiel.lat_deg);
  // A newer report replaces it.
  const LatLon next = PositionAt(kKiel, 200.0, 90.0);
  ASSERT_TRUE(table.Add(Position(211000001, next, 10.0, 90.0), 45.0));
  const AisTarget now = table.At(45.0)[0];
  EXPECT_DOUBLE_EQ(now.age_s, 0.0);
  EXPECT_NEAR(RangeBearingTo(kKiel, now.position).range_m, 200.0, 0.01);
}

TEST(AisTargetTable, LostAfterTheClassTimesThenRemoved) {
  AisTargetTable table;
  table.Add(Position(211000001, kKiel, 10.0, 0.0), 0.0);                   // class A, 10 kn: 60 s
  table.Add(Position(211000002, kKiel, 18.0, 0.0), 0.0);                   // class A, 18 kn: 36 s
  table.Add(Position(211000003, kKiel, 6.0, 0.0, /*class_b=*/true), 0.0);  // class B: 180 s
  const auto lost = [&](double t, uint32_t mmsi) {
    for (const AisTarget& a : table.At(t)) {
      if (a.mmsi == mmsi) return a.lost;
    }
    ADD_FAILURE() << mmsi << " not in the table at " << t;
    return false;
  };
  EXPECT_FALSE(lost(59.0, 211000001));
  EXPECT_TRUE(lost(61.0, 211000001));
  EXPECT_FALSE(lost(35.0, 211000002));
  EXPECT_TRUE(lost(37.0, 211000002));
  EXPECT_FALSE(lost(179.0, 211000003));
  EXPECT_TRUE(lost(181.0, 211000003));
  // Removed 400 s after being lost.
  // 211000002 goes at 436 s, 211000001 at 460 s, the class B station at 580 s.
  EXPECT_EQ(table.At(459.0).size(), 2u);
  EXPECT_EQ(table.At(581.0).size(), 0u);
}

TEST(AisLostAfterS, FollowsIec62388) {
  EXPECT_EQ(AisLostAfterS(false, 0.5, 1), 1080.0);  // at anchor
  EXPECT_EQ(AisLostAfterS(false, 5.0, 5), 60.0);    // moored but moving: not "moored"
  EXPECT_EQ(AisLostAfterS(false, 0.5, 0), 60.0);    // under way, slow
  EXPECT_EQ(AisLostAfterS(false, 14.0, 0), 60.0);
  EXPECT_EQ(AisLostAfterS(false, 20.0, 0), 36.0);
  EXPECT_EQ(AisLostAfterS(false, 30.0, 0), 30.0);
  EXPECT_EQ(AisLostAfterS(false, std::nullopt, std::nullopt), 60.0);
  EXPECT_EQ(AisLostAfterS(true, 1.0, std::nullopt), 1080.0);
  EXPECT_EQ(AisLostAfterS(true, 8.0, std::nullopt), 180.0);
}

TEST(AisTargetTable, StaticDataJoinsThePositionReports) {
  AisTargetTable table;
  AisMessage five;
  five.type = 5;
  five.mmsi = 211000001;
  AisStaticData& s = five.static_data.emplace();
  s.name = "BALTIC STAR";
  s.callsign = "DBST3";
  s.ship_type = 60;
  s.dimensions = AisDimensions{90, 30, 10, 12};
  EXPECT_TRUE(table.Add(five, 1.0));
  EXPECT_TRUE(table.At(1.0).empty());  // no position yet: not a target to show
  table.Add(Position(211000001, kKiel, 10.0, 0.0), 2.0);
  const AisTarget t = table.At(2.0).at(0);
  EXPECT_EQ(t.name, "BALTIC STAR");
  EXPECT_EQ(t.callsign, "DBST3");
  EXPECT_EQ(t.ship_type, 60);
  ASSERT_TRUE(t.dimensions);
  EXPECT_EQ(t.dimensions->length_m(), 120);
  EXPECT_EQ(table.status().static_reports, 1);
  EXPECT_EQ(table.status().position_reports, 1);
}

TEST(AisTargetTable, OwnShipVdoIgnoredAndItsMmsiToo) {
  AisTargetTable table;
  AisMessage own = Position(211999999, kKiel, 12.0, 40.0);
  own.own_ship = true;
  EXPECT_FALSE(table.Add(own, 0.0));
  // A second receiver repeating own ship's transmission as !AIVDM.
  EXPECT_FALSE(table.Add(Position(211999999, kKiel, 12.0, 40.0), 1.0));
  EXPECT_TRUE(table.At(1.0).empty());
  EXPECT_EQ(table.status().own_ship, 2);
}

TEST(AisTargetTable, BadFieldsIgnoredWithACount) {
  AisTargetTable table;
  table.Add(Position(211000001, {95.0, 10.0}, 10.0, 0.0), 0.0);  // latitude 95
  table.Add(Position(211000002, kKiel, std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0);
  table.Add(Position(211000003, kKiel, 10.0, 400.0), 0.0);  // COG 400
  table.Add(Position(211000004, {54.0, std::numeric_limits<double>::infinity()}, 10.0, 0.0), 0.0);
  table.Add(Position(0, kKiel, 10.0, 0.0), 0.0);  // MMSI 0
  AisMessage no_position = Position(211000005, kKiel, 10.0, 0.0);
  no_position.position->position.reset();  // "not available": not an error, not a target
  table.Add(no_position, 0.0);
  EXPECT_TRUE(table.At(0.0).empty());
  EXPECT_EQ(table.status().rejected, 5);
  EXPECT_EQ(table.status().no_position, 1);
  EXPECT_NE(table.status().last_rejection.find("MMSI 0"), std::string::npos)
      << table.status().last_rejection;
  // The good ones go on.
  table.Add(Position(211000006, kKiel, 10.0, 0.0), 0.0);
  EXPECT_EQ(table.At(0.0).size(), 1u);
}

TEST(AisTargetTable, ResetForgetsEverything) {
  AisTargetTable table;
  table.Add(Position(211000001, kKiel, 10.0, 0.0), 0.0);
  table.Reset();
  EXPECT_TRUE(table.At(0.0).empty());
  EXPECT_EQ(table.status().position_reports, 0);
}

}  // namespace
}  // namespace lookout
