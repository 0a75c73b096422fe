// Targets and alerts as sentences: TTM fields against hand-made targets, true or relative,
// one TTM a second, status L with distance 0 once a target is dropped, ALF/ALC/HBT.
#include "core/bridge/bridge_reporter.h"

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
  Target t = Tracked(5);
  t.course_sd_deg = 25.0;  // a track's first seconds: the course is still noise
  BridgeReporter reporter;
  NmeaSentence s = Parse(reporter.Update(0.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "Q");
  EXPECT_EQ(s.field(6), "");
  t.course_sd_deg = 4.0;
  t.covariance(2, 2) = t.covariance(3, 3) = 0.5;  // 1 m/s per axis: 2.7 kn s.d., too much
  s = Parse(reporter.Update(1.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "Q");
  t.covariance(2, 2) = t.covariance(3, 3) = 0.01;
  s = Parse(reporter.Update(2.0, {t}, {}, {}, {})[0]);
  EXPECT_EQ(s.field(12), "T");
  EXPECT_EQ(s.field(6), "270.0");
  // A buoy: no course to speak of, its (zero) speed known well: a vector.
  Target buoy = Tracked(6);
  buoy.speed_kn = 0.2;
  buoy.course_sd_deg = 90.0;
  EXPECT_TRUE(VectorSettled(buoy, 1.0, 10.0));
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
