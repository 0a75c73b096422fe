#include "core/io/nav_log.h"

#include "core/io/recording.h"
#include "core/util/check.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TempPath(const std::string& name) {
  return fs::temp_directory_path() / ("lookout_nav_log_" + std::to_string(getpid()) + "_" + name);
}

TEST(NavLog, FormatsTimeAndSentence) {
  EXPECT_EQ(FormatNavLogLine(12.0504, "$HEHDT,045.0,T*2B"), "12.050 $HEHDT,045.0,T*2B");
  EXPECT_THROW(FormatNavLogLine(NAN, "$HEHDT,045.0,T*2B"), Error);
  EXPECT_THROW(FormatNavLogLine(1.0, "$HEHDT,045.0,T*2B\r\n"), Error);
}

TEST(NavLog, BadLinesAreCountedAndNamedNeverFatal) {
  const fs::path path = TempPath("bad.nmea");
  std::ofstream(path) << "# a comment\n"
                      << "0.100 $HEHDT,045.0,T*2B\r\n"
                      << "\n"
                      << "x1.5 $HEHDT,045.0,T*2B\n"
                      << "0.200\n"
                      << "0.050 $GPRMC,garbage kept for the decoder\n"
                      << "0.300 !AIVDM,1,1,,A,15M67FC000G?ufbE`FepT@3n00Sa,0*5C\n";
  const NavLog log = ReadNavLog(path.string());
  fs::remove(path);
  EXPECT_EQ(log.bad_lines, 2);
  ASSERT_EQ(log.problems.size(), 2u);
  EXPECT_THAT(log.problems[0], HasSubstr("bad.nmea: line 4: the time 'x1.5' is not a number"));
  EXPECT_THAT(log.problems[1], HasSubstr("line 5: no sentence after the time 0.200"));
  // The line out of time order is sorted back in place.
  EXPECT_EQ(log.out_of_order, 1);
  ASSERT_EQ(log.sentences.size(), 3u);
  EXPECT_DOUBLE_EQ(log.sentences[0].time_s, 0.05);
  EXPECT_EQ(log.sentences[0].sentence, "$GPRMC,garbage kept for the decoder");
  EXPECT_DOUBLE_EQ(log.sentences[1].time_s, 0.1);
  EXPECT_EQ(log.sentences[1].sentence, "$HEHDT,045.0,T*2B");  // no '\r'
  EXPECT_DOUBLE_EQ(log.sentences[2].time_s, 0.3);
}

TEST(NavLog, MissingFileIsNamed) {
  try {
    ReadNavLog(TempPath("missing.nmea").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing.nmea: the navigation log cannot be read"));
  }
}

TEST(NavLog, RecordingCarriesTheNavigationStream) {
  const fs::path dir = TempPath("recording");
  RecordingInfo info;
  info.width_px = 32;
  info.height_px = 24;
  {
    RecordingWriter writer(dir.string(), info, "name: test\n");
    StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.right = frame.left.clone();
    writer.AppendNav(0.0, "$HEHDT,045.0,T*2B");
    writer.Write(frame);
    writer.AppendNav(0.05, "$HEHDT,045.1,T*2A");
  }
  {
    RecordingReader reader(dir.string());
    ASSERT_TRUE(reader.HasNav());
    const NavLog log = ReadNavLog(reader.NavPath());
    EXPECT_EQ(log.bad_lines, 0);
    ASSERT_EQ(log.sentences.size(), 2u);
    EXPECT_DOUBLE_EQ(log.sentences[1].time_s, 0.05);
    EXPECT_EQ(log.sentences[1].sentence, "$HEHDT,045.1,T*2A");
  }
  // A new recording in the same directory does not inherit the old stream; one without it
  // opens as before.
  {
    RecordingWriter writer(dir.string(), info, "name: test\n");
    StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.right = frame.left.clone();
    writer.Write(frame);
  }
  RecordingReader reader(dir.string());
  EXPECT_FALSE(reader.HasNav());
  EXPECT_EQ(reader.frame_count(), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lookout
