#include "core/io/truth_file.h"

#include "core/sim/frame_renderer.h"
#include "core/util/check.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TempFile(const std::string& name) {
  return fs::temp_directory_path() / ("lookout_truth_" + std::to_string(getpid()) + "_" + name);
}

// Truth lines as the simulator writes them (the format's producer), for a small scene: a ferry
// ahead crossing to starboard, and a buoy behind own ship.
fs::path SimulatedTruth(int frames) {
  const Scenario scenario = ParseScenario(
      "duration_s: 1\nfps: 10\n"
      "rig: {camera: {width_px: 160, height_px: 120, hfov_deg: 40}}\n"
      "own_ship: {speed_kn: 10, roll: {amplitude_deg: 2, period_s: 8}}\n"
      "targets:\n"
      "  - {name: ferry, type: ferry, length_m: 90, start: {x_m: -100, z_m: 900}, course_deg: 90,"
      " speed_kn: 12}\n"
      "  - {name: buoy, type: buoy, length_m: 2, start: {x_m: 0, z_m: -300}}\n",
      "truth_test.yaml");
  const StereoSimulator sim(scenario);
  const fs::path path = TempFile("truth.jsonl");
  std::ofstream out(path);
  for (int f = 0; f < frames; ++f) out << sim.Render(f).truth_json << "\n";
  return path;
}

std::string ErrorOf(const std::string& text) {
  const fs::path path = TempFile("bad.jsonl");
  std::ofstream(path) << text;
  std::string message;
  try {
    ReadTruthFrames(path.string());
  } catch (const Error& e) {
    message = e.what();
  }
  fs::remove(path);
  return message;
}

TEST(ReadTruthFrames, ReadsWhatTheSimulatorWrites) {
  const fs::path path = SimulatedTruth(3);
  const std::vector<TruthFrame> frames = ReadTruthFrames(path.string());
  const std::vector<Attitude> attitudes = ReadTruthAttitudes(path.string());
  fs::remove(path);
  ASSERT_EQ(frames.size(), 3u);
  ASSERT_EQ(attitudes.size(), 3u);
  EXPECT_EQ(frames[2].frame, 2);
  EXPECT_DOUBLE_EQ(frames[2].time_s, 0.2);
  EXPECT_DOUBLE_EQ(frames[0].own_speed_kn, 10.0);
  ASSERT_EQ(frames[0].targets.size(), 2u);
  const TruthTarget& ferry = frames[0].targets[0];
  EXPECT_EQ(ferry.name, "ferry");
  EXPECT_EQ(ferry.type, "ferry");
  EXPECT_DOUBLE_EQ(ferry.length_m, 90.0);
  EXPECT_NEAR(ferry.position_m.x(), -100.0, 1e-9);
  EXPECT_NEAR(ferry.position_m.z(), 900.0, 1e-9);
  EXPECT_NEAR(ferry.range_m, std::hypot(100.0, 900.0), 1e-9);
  EXPECT_DOUBLE_EQ(ferry.course_deg, 90.0);
  EXPECT_DOUBLE_EQ(ferry.speed_kn, 12.0);
  EXPECT_EQ(ferry.left.state, TruthViewState::kVisible);
  ASSERT_TRUE(ferry.left.box_px.has_value());
  EXPECT_LT((*ferry.left.box_px)[0], (*ferry.left.box_px)[2]);
  // Behind the cameras: out of view, and no box.
  const TruthTarget& buoy = frames[0].targets[1];
  EXPECT_EQ(buoy.left.state, TruthViewState::kOutOfView);
  EXPECT_FALSE(buoy.left.box_px.has_value());
  EXPECT_STREQ(TruthViewStateName(buoy.right.state), "out_of_view");
}

TEST(ReadTruthFrames, MissingFieldIsNamedWithItsPath) {
  const std::string line =
      R"({"frame": 0, "time_s": 0, "own_ship": {"speed_kn": 5}, "targets": [)"
      R"({"name": "a", "type": "cargo", "length_m": 100, "position_m": [0, 0, 900],)"
      R"( "range_m": 900, "bearing_deg": 0, "course_deg": 90, "speed_kn": 10,)"
      R"( "views": {"left": {"state": "visible"}, "right": {}}}]})";
  EXPECT_THAT(ErrorOf("\n" + line + "\n"),
              HasSubstr("bad.jsonl: line 2: targets[0].views.right.state: missing"));
}

TEST(ReadTruthFrames, BadValuesAreNamed) {
  EXPECT_THAT(ErrorOf(R"({"frame": 0, "time_s": "soon"})"),
              HasSubstr("line 1: time_s: must be a number, got \"soon\""));
  EXPECT_THAT(ErrorOf("{\"frame\": 0,\n"), HasSubstr("bad.jsonl: line 1: not valid JSON"));
  EXPECT_THAT(ErrorOf(R"({"frame": 0, "time_s": 0, "own_ship": {"speed_kn": 5}, "targets": [)"
                      R"({"name": "a", "type": "cargo", "length_m": 100, "position_m": [0, 900],)"
                      R"( "range_m": 900, "bearing_deg": 0, "course_deg": 90, "speed_kn": 10}]})"),
              HasSubstr("targets[0].position_m: must be a list of 3 numbers"));
}

TEST(ReadTruthAttitudes, MissingFileIsNamed) {
  try {
    ReadTruthAttitudes("/nonexistent/truth.jsonl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/truth.jsonl: ground truth file not found"));
  }
}

}  // namespace
}  // namespace lookout
