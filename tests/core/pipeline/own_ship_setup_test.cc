#include "core/pipeline/own_ship_setup.h"

#include "core/io/recording.h"
#include "core/io/truth_file.h"
#include "core/nav/nmea_encode.h"
#include "core/util/units.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Own ship turning to starboard at 6 deg/s from 090 at 10 kn, its COG 5 deg to starboard of
// the heading (a current): HDT and ROT at 10 Hz, RMC at 1 Hz, for 20 s.
NavLog TurningLog() {
  NavLog log;
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    HdtData hdt;
    hdt.heading_deg = std::fmod(90.0 + 6.0 * t, 360.0);
    RotData rot;
    rot.valid = true;
    rot.rot_deg_per_min = 360.0;
    log.sentences.push_back({t + 0.01, EncodeHdt(hdt)});
    log.sentences.push_back({t + 0.011, EncodeRot(rot)});
    if (k % 10 == 0) {
      RmcData rmc;
      rmc.valid = true;
      rmc.utc = UtcTime{12, 0, t};
      rmc.position = LatLon{54.0, 10.0 + 0.0001 * t};
      rmc.sog_kn = 10.0;
      rmc.cog_deg = std::fmod(95.0 + 6.0 * t, 360.0);
      log.sentences.push_back({t + 0.05, EncodeRmc(rmc)});
    }
  }
  log.sentences.push_back({20.5, "$HEHDT,bad*00"});
  return log;
}

StereoFrame FrameAt(int64_t index, double time_s) {
  StereoFrame f;
  f.index = index;
  f.left_time_s = f.right_time_s = time_s;
  return f;
}

TEST(NavOwnShip, HeadingCourseAndSpeedFromTheSentencesUpToEachFrame) {
  const std::unique_ptr<OwnShipSource> own =
      NavOwnShip(TurningLog(), "nav.nmea", TruthOwnShip({}, {}, OwnShipSetup{}));
  for (int f = 20; f < 190; f += 7) {
    const double t = 0.1 * f + 0.04;  // between two heading samples: extrapolated by ROT
    const OwnShipInput in = own->At(FrameAt(f, t));
    ASSERT_TRUE(in.heading_deg) << t;
    EXPECT_NEAR(std::remainder(*in.heading_deg - (90.0 + 6.0 * t), 360.0), 0.0, 0.1) << t;
    EXPECT_EQ(in.heading_source, "HEHDT");
    ASSERT_TRUE(in.velocity_mps && in.sog_kn && in.position);
    EXPECT_NEAR(*in.sog_kn, 10.0, 1e-9);
    // COG 5 deg to starboard of the heading: the velocity points 5 deg right of +Z.
    EXPECT_NEAR(in.velocity_mps->norm(), 10.0 * kKnotMps, 1e-6);
    EXPECT_NEAR(std::atan2(in.velocity_mps->x(), in.velocity_mps->y()) * 180.0 / M_PI, 5.0, 1.0)
        << t;
  }
  // No sentence after the frame is used: before the first heading there is none.
  EXPECT_FALSE(own->At(FrameAt(0, 0.005)).heading_deg);
}

TEST(NavOwnShip, FramesInAnyOrderGiveTheSameOwnShip) {
  const std::unique_ptr<OwnShipSource> in_order =
      NavOwnShip(TurningLog(), "nav.nmea", TruthOwnShip({}, {}, OwnShipSetup{}));
  const std::unique_ptr<OwnShipSource> shuffled =
      NavOwnShip(TurningLog(), "nav.nmea", TruthOwnShip({}, {}, OwnShipSetup{}));
  std::vector<OwnShipInput> expected;
  for (int f = 0; f < 190; ++f) expected.push_back(in_order->At(FrameAt(f, 0.1 * f + 0.04)));
  for (int f : {150, 20, 21, 189, 3, 100, 101, 60}) {
    const OwnShipInput in = shuffled->At(FrameAt(f, 0.1 * f + 0.04));
    ASSERT_EQ(in.heading_deg.has_value(), expected[f].heading_deg.has_value()) << f;
    if (in.heading_deg) {
      EXPECT_NEAR(*in.heading_deg, *expected[f].heading_deg, 1e-9) << f;
    }
    ASSERT_EQ(in.sog_kn.has_value(), expected[f].sog_kn.has_value()) << f;
  }
}

TEST(NavOwnShip, DescribesTheStreamAndItsBadSentences) {
  NavLog log = TurningLog();
  log.bad_lines = 1;
  log.problems.push_back("nav.nmea: line 3: the time 'x' is not a number");
  const std::string d =
      NavOwnShip(log, "nav.nmea", TruthOwnShip({}, {}, OwnShipSetup{}))->Describe();
  EXPECT_THAT(d, HasSubstr("attitude from the sea-sky line"));
  EXPECT_THAT(d, HasSubstr("own motion from nav.nmea"));
  EXPECT_THAT(d, HasSubstr("heading HEHDT"));
  EXPECT_THAT(d, HasSubstr("COG/SOG GPRMC"));
  EXPECT_THAT(d, HasSubstr("rejected 1"));
  EXPECT_THAT(d, HasSubstr("line 3: the time 'x' is not a number"));
}

TEST(RecordingOwnShip, PrefersTheNavigationStreamToTheTruth) {
  const fs::path dir = fs::temp_directory_path() / ("lookout_own_ship_" + std::to_string(getpid()));
  RecordingInfo info;
  info.width_px = 32;
  info.height_px = 24;
  {
    RecordingWriter writer(dir.string(), info, "name: test\n");
    StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.right = frame.left.clone();
    writer.Write(frame);
    writer.AppendTruth(
        R"({"frame": 0, "time_s": 0, "own_ship": {"speed_kn": 5, "heading_deg": 10, "cog_deg": 10},)"
        R"( "cameras": {"left": {"roll_deg": 1, "pitch_deg": 0}}, "targets": []})");
  }
  {
    RecordingReader reader(dir.string());
    const std::unique_ptr<OwnShipSource> truth = RecordingOwnShip(reader, OwnShipSetup{});
    EXPECT_THAT(truth->Describe(), HasSubstr("from truth.jsonl"));
    const OwnShipInput in = truth->At(FrameAt(0, 0.0));
    EXPECT_NEAR(*in.heading_deg, 10.0, 1e-9);
    EXPECT_NEAR(in.velocity_mps->y(), 5.0 * kKnotMps, 1e-9);
  }
  {
    RecordingWriter writer(dir.string(), info, "name: test\n");
    StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.right = frame.left.clone();
    HdtData hdt;
    hdt.heading_deg = 123.4;
    writer.AppendNav(0.0, EncodeHdt(hdt));
    writer.Write(frame);
    writer.AppendTruth(
        R"({"frame": 0, "time_s": 0, "own_ship": {"speed_kn": 5, "heading_deg": 10, "cog_deg": 10},)"
        R"( "cameras": {"left": {"roll_deg": 1, "pitch_deg": 0}}, "targets": []})");
  }
  RecordingReader reader(dir.string());
  OwnShipSetup setup;
  setup.attitude = AttitudeFrom::kTruth;
  const std::unique_ptr<OwnShipSource> nav = RecordingOwnShip(reader, setup);
  EXPECT_THAT(nav->Describe(), HasSubstr("attitude from truth.jsonl, own motion from nav.nmea"));
  const OwnShipInput in = nav->At(FrameAt(0, 0.0));
  EXPECT_NEAR(*in.heading_deg, 123.4, 1e-9);  // the gyro's, not the truth's
  EXPECT_FALSE(in.velocity_mps);              // no GNSS sentence: unknown
  EXPECT_NEAR(in.attitude->roll_deg, 1.0, 1e-9);
  // A speed given by the user overrides both.
  setup.speed_kn = 7.0;
  const OwnShipInput given = RecordingOwnShip(reader, setup)->At(FrameAt(0, 0.0));
  EXPECT_FALSE(given.heading_deg);
  EXPECT_NEAR(given.velocity_mps->y(), 7.0 * kKnotMps, 1e-9);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lookout
