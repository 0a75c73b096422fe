#include "core/nav/own_ship_state.h"

#include "core/util/check.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// Receive times are a fake steady clock: the tests pass them in, nothing reads a real clock.

HdtData Hdt(double heading_deg) { return HdtData{heading_deg}; }

HdgData Hdg(double true_heading_deg) {
  HdgData d;
  d.heading_deg = true_heading_deg;
  return d;
}

RmcData Rmc(double lat_deg, double lon_deg, double cog_deg, double sog_kn) {
  RmcData d;
  d.valid = true;
  d.position = LatLon{lat_deg, lon_deg};
  d.cog_deg = cog_deg;
  d.sog_kn = sog_kn;
  return d;
}

RotData Rot(double rot_deg_per_min) {
  RotData d;
  d.valid = true;
  d.rot_deg_per_min = rot_deg_per_min;
  return d;
}

TEST(OwnShipState, EmptyStateHasNothing) {
  const OwnShipSnapshot s = OwnShipState().At(10.0);
  EXPECT_FALSE(s.position.value);
  EXPECT_TRUE(s.position.stale);
  EXPECT_FALSE(s.heading_deg.value);
  EXPECT_FALSE(s.heading_kind);
  EXPECT_FALSE(s.utc_s.value);
}

TEST(OwnShipState, HeadingPriorityHdtOverHdgOverCog) {
  OwnShipState state;
  for (int i = 0; i <= 10; ++i) {
    const double t = i * 0.5;
    state.Add(Rmc(54.0, 10.0, 30.0, 8.0), "GPRMC", t);
    state.Add(Hdg(20.0), "HCHDG", t);
    if (t <= 2.0) state.Add(Hdt(10.0), "HEHDT", t);
  }
  OwnShipSnapshot s = state.At(2.0);
  EXPECT_EQ(s.heading_kind, HeadingKind::kTrue);
  EXPECT_EQ(s.heading_deg.source, "HEHDT");
  EXPECT_DOUBLE_EQ(s.heading_deg.value.value(), 10.0);
  // The gyro stopped at 2 s: 2 s later its heading is stale and the compass takes over.
  s = state.At(4.5);
  EXPECT_EQ(s.heading_kind, HeadingKind::kMagnetic);
  EXPECT_EQ(s.heading_deg.source, "HCHDG");
  EXPECT_DOUBLE_EQ(s.heading_deg.value.value(), 20.0);
  EXPECT_TRUE(s.heading_deg.valid());
  // COG stands in when neither is there.
  OwnShipState cog_only;
  cog_only.Add(Rmc(54.0, 10.0, 30.0, 8.0), "GPRMC", 0.0);
  s = cog_only.At(0.5);
  EXPECT_EQ(s.heading_kind, HeadingKind::kCourse);
  EXPECT_EQ(s.heading_deg.source, "GPRMC COG");
  EXPECT_DOUBLE_EQ(s.heading_deg.value.value(), 30.0);
}

TEST(OwnShipState, ThsCountsAsTrueHeading) {
  OwnShipState state;
  state.Add(Hdg(20.0), "HCHDG", 0.0);
  ThsData ths;
  ths.valid = true;
  ths.mode = 'A';
  ths.heading_deg = 11.0;
  state.Add(ths, "HETHS", 0.0);
  EXPECT_EQ(state.At(0.1).heading_deg.source, "HETHS");
}

TEST(OwnShipState, NoCogHeadingWhenSlow) {
  OwnShipState state;
  state.Add(Rmc(54.0, 10.0, 30.0, 1.0), "GPRMC", 0.0);  // COG wanders at 1 kn
  const OwnShipSnapshot s = state.At(0.0);
  EXPECT_FALSE(s.heading_deg.value);
  EXPECT_DOUBLE_EQ(s.cog_deg.value.value(), 30.0);
}

TEST(OwnShipState, InvalidDataIgnored) {
  OwnShipState state;
  RmcData rmc = Rmc(54.0, 10.0, 30.0, 8.0);
  rmc.valid = false;  // status V
  state.Add(rmc, "GPRMC", 0.0);
  GgaData gga;
  gga.quality = 0;
  gga.position = LatLon{1.0, 2.0};
  state.Add(gga, "GPGGA", 0.0);
  ThsData ths;
  ths.mode = 'V';
  ths.heading_deg = 11.0;
  state.Add(ths, "HETHS", 0.0);
  RotData rot = Rot(30.0);
  rot.valid = false;
  state.Add(rot, "HEROT", 0.0);
  OsdData osd;
  osd.heading_deg = 40.0;
  osd.heading_valid = false;
  osd.course_deg = 41.0;
  osd.course_reference = 'W';  // through the water: not a COG
  osd.speed_kn = 10.0;
  osd.speed_reference = 'W';
  state.Add(osd, "RAOSD", 0.0);
  const OwnShipSnapshot s = state.At(0.0);
  EXPECT_FALSE(s.position.value);
  EXPECT_FALSE(s.heading_deg.value);
  EXPECT_FALSE(s.rot_deg_per_min.value);
  EXPECT_FALSE(s.cog_deg.value);
}

TEST(OwnShipState, DecodedSentencesFeedIt) {
  OwnShipState state;
  state.Add(DecodeNmeaLine("$HEHDT,274.07,T*19"), 1.0);
  state.Add(DecodeNmeaLine("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A"),
            1.0);
  state.Add(DecodeNmeaLine("$HEHDT,NaN,T*60"), 1.5);  // rejected: changes nothing
  const OwnShipSnapshot s = state.At(1.0);
  EXPECT_DOUBLE_EQ(s.heading_deg.value.value(), 274.07);
  EXPECT_EQ(s.position.source, "GPRMC");
  EXPECT_NEAR(s.position.value->lat_deg, 48.1173, 1e-9);
  EXPECT_DOUBLE_EQ(s.sog_kn.value.value(), 22.4);
  EXPECT_DOUBLE_EQ(s.utc_s.value.value(), 12 * 3600 + 35 * 60 + 19);
}

TEST(OwnShipState, StaleAfterTheDefaultAges) {
  OwnShipState state;
  state.Add(Rmc(54.0, 10.0, 30.0, 0.0), "GPRMC", 0.0);
  state.Add(Hdt(10.0), "HEHDT", 0.0);
  EXPECT_TRUE(state.At(1.9).heading_deg.valid());
  EXPECT_FALSE(state.At(2.1).heading_deg.valid());
  EXPECT_TRUE(state.At(2.1).heading_deg.value);  // kept, but marked stale
  EXPECT_TRUE(state.At(4.9).position.valid());
  const OwnShipSnapshot late = state.At(5.1);
  EXPECT_TRUE(late.position.stale);
  EXPECT_NEAR(late.position.age_s, 5.1, 1e-12);
}

TEST(OwnShipState, StaleAgesConfigurable) {
  OwnShipOptions options;
  options.heading_stale_s = 0.5;
  options.position_stale_s = 1.0;
  OwnShipState state(options);
  state.Add(Rmc(54.0, 10.0, 30.0, 0.0), "GPRMC", 0.0);
  state.Add(Hdt(10.0), "HEHDT", 0.0);
  EXPECT_FALSE(state.At(0.6).heading_deg.valid());
  EXPECT_FALSE(state.At(1.1).position.valid());
}

TEST(OwnShipState, HeadingInterpolatesAcrossNorth) {
  OwnShipState state;
  state.Add(Hdt(359.0), "HEHDT", 0.0);
  state.Add(Hdt(1.0), "HEHDT", 1.0);
  EXPECT_NEAR(state.At(0.5).heading_deg.value.value(), 0.0, 1e-9);
  EXPECT_NEAR(state.At(0.25).heading_deg.value.value(), 359.5, 1e-9);
}

TEST(OwnShipState, HeadingExtrapolatesByRateOfTurn) {
  OwnShipState state;
  state.Add(Hdt(10.0), "HEHDT", 0.0);
  state.Add(Rot(60.0), "HEROT", 0.0);  // 1 deg/s to starboard
  EXPECT_NEAR(state.At(1.0).heading_deg.value.value(), 11.0, 1e-9);
  // Never further than the heading's stale limit (2 s).
  EXPECT_NEAR(state.At(1.9).heading_deg.value.value(), 11.9, 1e-9);
  state.Add(Rot(60.0), "HEROT", 2.5);
  EXPECT_NEAR(state.At(3.0).heading_deg.value.value(), 12.0, 1e-9);
}

TEST(OwnShipState, HeadingExtrapolatesByLastTwoSamplesWithoutRot) {
  OwnShipState state;
  state.Add(Hdt(359.0), "HEHDT", 0.0);
  state.Add(Hdt(1.0), "HEHDT", 1.0);  // 2 deg/s through north
  EXPECT_NEAR(state.At(1.5).heading_deg.value.value(), 2.0, 1e-9);
  OwnShipState port;
  port.Add(Hdt(1.0), "HEHDT", 0.0);
  port.Add(Hdt(359.0), "HEHDT", 0.1);  // 20 deg/s to port
  EXPECT_NEAR(port.At(0.2).heading_deg.value.value(), 357.0, 1e-9);
}

TEST(OwnShipState, PositionExtrapolatesBySogAndCog) {
  OwnShipState state;
  state.Add(Rmc(60.0, 5.0, 0.0, 12.0), "GPRMC", 0.0);
  // 12 kn for 3 s is 0.01 NM: a hundredth of a minute of latitude.
  OwnShipSnapshot s = state.At(3.0);
  EXPECT_NEAR(s.position.value->lat_deg, 60.0 + 0.01 / 60.0, 1e-12);
  EXPECT_NEAR(s.position.value->lon_deg, 5.0, 1e-12);
  OwnShipState east;
  east.Add(Rmc(60.0, 5.0, 90.0, 12.0), "GPRMC", 0.0);
  s = east.At(3.0);  // at 60 N a minute of longitude is half a mile
  EXPECT_NEAR(s.position.value->lat_deg, 60.0, 1e-9);
  EXPECT_NEAR(s.position.value->lon_deg, 5.0 + 0.02 / 60.0, 1e-9);
}

TEST(OwnShipState, PositionInterpolatesBetweenFixes) {
  OwnShipState state;
  state.Add(Rmc(10.0, 179.9995, 90.0, 0.0), "GPRMC", 0.0);
  state.Add(Rmc(10.001, -179.9995, 90.0, 0.0), "GPRMC", 1.0);  // across the date line
  const OwnShipSnapshot s = state.At(0.5);
  EXPECT_NEAR(s.position.value->lat_deg, 10.0005, 1e-9);
  EXPECT_NEAR(std::abs(s.position.value->lon_deg), 180.0, 1e-9);
  EXPECT_NEAR(s.position.age_s, 0.5, 1e-12);
}

TEST(OwnShipState, SamplesOutOfOrderAreSorted) {
  OwnShipState state;
  state.Add(Hdt(20.0), "HEHDT", 1.0);
  state.Add(Hdt(10.0), "HEHDT", 0.0);
  EXPECT_NEAR(state.At(0.5).heading_deg.value.value(), 15.0, 1e-9);
}

TEST(OwnShipState, CompassTakesGnssVariation) {
  OwnShipState state;
  RmcData rmc = Rmc(54.0, 10.0, 30.0, 0.0);
  rmc.magnetic_variation_deg = -3.0;  // 3 W
  state.Add(rmc, "GPRMC", 0.0);
  HdgData hdg;
  hdg.magnetic_heading_deg = 100.0;  // no variation of its own
  state.Add(hdg, "HCHDG", 0.0);
  const OwnShipSnapshot s = state.At(0.0);
  EXPECT_EQ(s.heading_kind, HeadingKind::kMagnetic);
  EXPECT_DOUBLE_EQ(s.heading_deg.value.value(), 97.0);
}

TEST(OwnShipState, UtcCarriedOnByTheSteadyClock) {
  OwnShipState state;
  ZdaData zda;
  zda.utc = UtcTime{23, 59, 59.0};
  state.Add(zda, "GPZDA", 100.0);
  EXPECT_DOUBLE_EQ(state.At(100.5).utc_s.value.value(), 86399.5);
  EXPECT_DOUBLE_EQ(state.At(102.0).utc_s.value.value(), 1.0);  // past midnight
}

TEST(OwnShipState, ResetForgets) {
  OwnShipState state;
  state.Add(Hdt(10.0), "HEHDT", 0.0);
  state.Reset();
  EXPECT_FALSE(state.At(0.0).heading_deg.value);
}

TEST(OwnShipOptions, CheckUsesTheParameterTable) {
  OwnShipOptions options;
  EXPECT_NO_THROW(options.Check());
  options.heading_stale_s = 0.0;
  EXPECT_THROW(options.Check(), Error);
  EXPECT_THROW(OwnShipState{options}, Error);
  const ParameterTable<OwnShipOptions>& table = OwnShipParameters();
  ASSERT_NE(table.Find("position_stale_s"), nullptr);
  EXPECT_EQ(table.Find("position_stale_s")->info.unit, "s");
  EXPECT_DOUBLE_EQ(table.Find("position_stale_s")->get(OwnShipOptions{}), 5.0);
  EXPECT_DOUBLE_EQ(table.Find("heading_stale_s")->get(OwnShipOptions{}), 2.0);
}

}  // namespace
}  // namespace lookout
