// Targets and alerts as sentences: TTM fields against hand-made targets, true or relative,
// one TTM a second, status L with distance 0 once a target is dropped, ALF/ALC/HBT.
#include "core/bridge/bridge_reporter.h"

#include "core/nav/geodesy.h"
#include "core/nav/nmea_sentence.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

Target Tracked(int id) {
  Target t;
  t.id = id;
  t.state = TrackState::kTracking;
  t.range_m = 1.25 * 1852.0;
  t.bearing_deg = 45.0;
  t.course_deg = 270.0;
  t.speed_kn = 12.3;
  t.cpa_m = 0.30 * 1852.0;
  t.tcpa_s = 4.5 * 60.0;
  t.course_sd_deg = 2.0;  // a settled vector: velocity s.d. 0.1 m/s per axis
  t.covariance(2, 2) = t.covariance(3, 3) = 0.01;
  t.vector_valid = true;
  return t;
}

NmeaSentence Parse(const std::string& line) {
  EXPECT_LE(line.size() + 2, 82u) << line;
  const NmeaParseResult r = ParseNmeaSentence(line);
  EXPECT_TRUE(r.ok()) << line << ": " << r.message;
  return r.sentence;
}

TEST(BridgeReporter, TtmFieldsTrueWithAHeading) {
  OwnShipFix own;
  own.heading_deg = 0.0;
  own.utc_s = 12 * 3600 + 35 * 60 + 19;
  BridgeReporter reporter;
  const std::vector<std::string> out = reporter.Update(0.0, {Tracked(1)}, {}, {}, own);
  ASSERT_GE(out.size(), 1u);
  // The issue's example, from the same values.
  EXPECT_EQ(out[0], "$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,,123519.00,A*75");
}

TEST(BridgeReporter, RelativeWithoutAHeadingAndTrueBearingWithOne) {
  BridgeReporter reporter;
  NmeaSentence s = Parse(reporter.Update(0.0, {Tracked(2)}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(3), "045.0");
  EXPECT_EQ(s.field(4), "R");
  EXPECT_EQ(s.field(7), "R");
  EXPECT_EQ(s.field(14), "");  // no UTC without own-ship time
  OwnShipFix own;
  own.heading_deg = 330.0;
  BridgeReporter with_heading;
  s = Parse(with_heading.Update(0.0, {Tracked(2)}, {}, {}, own)[0]);
  EXPECT_EQ(s.field(3), "015.0");  // 330 + 45
  EXPECT_EQ(s.field(4), "T");
  EXPECT_EQ(s.field(6), "240.0");  // 330 + 270
}

TEST(BridgeReporter, AcquiringTargetIsQueryWithoutVector) {
  Target t = Tracked(3);
  t.state = TrackState::kAcquiring;
  BridgeReporter reporter;
  const NmeaSentence s = Parse(reporter.Update(0.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "Q");
  EXPECT_EQ(s.field(5), "");  // speed
  EXPECT_EQ(s.field(6), "");  // course
  EXPECT_EQ(s.field(8), "");  // CPA
}

TEST(BridgeReporter, UnsettledVectorIsNotSent) {
  // The rule itself is the tracker's (VectorValid, tests/core/track); here its flag.
  Target t = Tracked(5);
  t.vector_valid = false;  // a track's first seconds: the course is still noise
  BridgeReporter reporter;
  NmeaSentence s = Parse(reporter.Update(0.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "Q");
  EXPECT_EQ(s.field(6), "");
  EXPECT_EQ(s.field(8), "");  // nor CPA
  t.vector_valid = true;
  s = Parse(reporter.Update(1.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "T");
  EXPECT_EQ(s.field(6), "270.0");
}

TEST(BridgeReporter, OncePerIntervalThenOneLostOnDrop) {
  BridgeReportOptions o;
  o.alerts = false;
  BridgeReporter reporter(o);
  int ttm = 0;
  for (int f = 0; f < 30; ++f) ttm += reporter.Update(f * 0.1, {Tracked(4)}, {}, {}, {}).size();
  EXPECT_EQ(ttm, 3);  // at 0, 1 and 2 s
  const std::vector<std::string> dropped = reporter.Update(3.0, {}, {}, {}, {});
  ASSERT_EQ(dropped.size(), 1u);
  const NmeaSentence s = Parse(dropped[0]);
  EXPECT_EQ(s.field(1), "04");
  EXPECT_EQ(s.field(12), "L");
  EXPECT_EQ(std::stod(std::string(s.field(2))), 0.0);
  EXPECT_TRUE(reporter.Update(3.1, {}, {}, {}, {}).empty());  // L once only
}

// A target fused with AIS goes out under the AIS name (its MMSI while the name has not come),
// also in its last L; TLL only when asked and own position is valid.
TEST(BridgeReporter, FusedTargetNamedAndTllWhenAsked) {
  Target t = Tracked(3);
  t.xz_m = t.range_m * Eigen::Vector2d(std::sqrt(0.5), std::sqrt(0.5));  // 45 deg relative
  TargetIdentity fused;
  fused.target_id = 3;
  fused.source = TargetSource::kFused;
  fused.mmsi = 211876540;
  fused.name = "BALTIC STAR";
  OwnShipFix own;
  own.heading_deg = 40.0;
  own.position = LatLon{54.52, 10.42};
  BridgeReporter plain;  // TLL off by default
  std::vector<std::string> out = plain.Update(0.0, {t}, {}, {}, own, {fused});
  ASSERT_EQ(out.size(), 3u);  // TTM, ALC, HBT
  EXPECT_EQ(Parse(out[0]).field(11), "BALTIC STAR");
  fused.name.clear();
  EXPECT_EQ(Parse(plain.Update(1.0, {t}, {}, {}, own, {fused})[0]).field(11), "211876540");

  BridgeReportOptions options;
  options.tll = true;
  BridgeReporter reporter(options);
  out = reporter.Update(0.0, {t}, {}, {}, own, {fused});
  ASSERT_GE(out.size(), 2u);
  const NmeaSentence tll = Parse(out[1]);
  ASSERT_EQ(tll.formatter, "TLL");
  EXPECT_EQ(tll.field(1), "03");
  const LatLon expected = PositionAt(*own.position, t.range_m, 85.0);
  const auto degrees = [](std::string_view field, int deg_digits) {
    const std::string ddmm(field);
    return std::stod(ddmm.substr(0, deg_digits)) + std::stod(ddmm.substr(deg_digits)) / 60.0;
  };
  EXPECT_NEAR(degrees(tll.field(2), 2), expected.lat_deg, 1e-5);  // 1 m
  EXPECT_NEAR(degrees(tll.field(4), 3), expected.lon_deg, 1e-5);
  EXPECT_EQ(tll.field(6), "211876540");
  // Without own position: no TLL. Dropped: its L under the name it went out with.
  own.position.reset();
  for (const std::string& s : reporter.Update(1.0, {t}, {}, {}, own, {fused}))
    EXPECT_EQ(s.find("TLL"), std::string::npos) << s;
  out = reporter.Update(2.0, {}, {}, {}, own, {});
  ASSERT_GE(out.size(), 1u);
  const NmeaSentence lost = Parse(out[0]);
  EXPECT_EQ(lost.field(12), "L");
  EXPECT_EQ(lost.field(11), "211876540");
}

TEST(BridgeReporter, AlertChangesAsAlfAndCyclicAlcAndHbt) {
  BridgeReporter reporter;
  AlertChange raised;
  raised.time_s = 0.0;
  raised.alert.key = {static_cast<int>(AlertKind::kCpaTcpa), 4};
  raised.alert.priority = AlertPriority::kAlarm;
  raised.alert.state = AlertState::kActiveUnacknowledged;
  raised.alert.text = "Target 4 CPA";
  std::vector<std::string> out = reporter.Update(0.0, {}, {raised}, {raised.alert}, {});
  int alf = 0, alc = 0, hbt = 0;
  for (const std::string& line : out) {
    const NmeaSentence s = Parse(line);
    alf += s.formatter == "ALF";
    alc += s.formatter == "ALC";
    hbt += s.formatter == "HBT";
  }
  EXPECT_EQ(alf, 1);
  EXPECT_EQ(alc, 1);
  EXPECT_EQ(hbt, 1);
  EXPECT_TRUE(reporter.Update(10.0, {}, {}, {raised.alert}, {}).empty());  // nothing due
  out = reporter.Update(30.0, {}, {}, {raised.alert}, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(Parse(out[0]).formatter, "ALC");
}

}  // namespace
}  // namespace lookout
