// Issue 18's measured figure: own ship turning at 3 deg/s at 10 kn, own motion from the
// simulated NMEA (nav.nmea: HDT, ROT, RMC, VTG, GGA), not from the truth; a ship 1.5 km off,
// its true course within 3 deg and speed within 0.5 kn 60 s after acquisition. The scenario
// (resources/scenarios/nav/turning.yaml) is rendered, processed and scored in-process, cut to
// 70 s.
#include "core/eval/track_evaluation.h"
#include "core/io/nav_log.h"
#include "core/io/truth_file.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/pipeline/track_rows.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/nav_stream.h"
#include "core/sim/scenario.h"
#include "core/util/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

TEST(NavGoals, TrueMotionWhileTurningFromTheNavigationStream) {
  const std::string path =
      std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/nav/turning.yaml";
  Scenario scenario = ParseScenario(ReadTextFile(path, "scenario"), path);
  scenario.duration_s = 70.0;  // acquisition in the first seconds, then 60 s and some
  const StereoSimulator simulator(scenario);
  const fs::path dir =
      fs::temp_directory_path() / ("lookout_nav_goals_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string truth_path = (dir / "truth.jsonl").string();
  const std::string nav_path = (dir / "nav.nmea").string();
  std::vector<StereoFrame> frames;
  {
    std::ofstream truth(truth_path);
    for (int f = 0; f < simulator.FrameCount(); ++f) {
      SimulatedFrame s = simulator.Render(f);
      truth << s.truth_json << "\n";
      frames.push_back(std::move(s.frame));
    }
    std::ofstream nav(nav_path);
    for (const TimedSentence& s :
         SimulateNavSentences(simulator.scene(), 0.0, scenario.duration_s)) {
      nav << FormatNavLogLine(s.time_s, s.sentence) << "\n";
    }
  }
  const std::vector<TruthFrame> truth = ReadTruthFrames(truth_path);
  const std::vector<Attitude> attitudes = ReadTruthAttitudes(truth_path);
  const NavLog log = ReadNavLog(nav_path);
  fs::remove_all(dir);
  ASSERT_EQ(log.bad_lines, 0);

  // Attitude from the truth as in the suite's goals; heading, COG, SOG and position from the
  // navigation stream only.
  OwnShipSetup setup;
  setup.attitude = AttitudeFrom::kTruth;
  std::unique_ptr<OwnShipSource> own_ship =
      NavOwnShip(log, "nav.nmea", TruthOwnShip({}, attitudes, setup));
  EXPECT_NE(own_ship->Describe().find("heading HEHDT"), std::string::npos) << own_ship->Describe();
  const StereoRig rig = ScenarioRig(scenario);
  const std::unique_ptr<FrameAnalyzer> analyzer =
      MakePipelineAnalyzer(rig, nullptr, std::move(own_ship), path);
  std::vector<TrackRow> rows;
  double heading_error_max_deg = 0.0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const FrameResult r = analyzer->Analyze(frames[f]);
    // The first heading and fix arrive 10 and 50 ms after the start.
    if (r.time_s >= 0.1) {
      ASSERT_TRUE(r.own_ship.heading_deg && r.own_ship.velocity_mps) << "frame " << f;
      heading_error_max_deg = std::max(
          heading_error_max_deg,
          std::abs(std::remainder(*r.own_ship.heading_deg - *truth[f].own_heading_deg, 360.0)));
    }
    for (const Target& t : r.targets) {
      EXPECT_TRUE(t.true_motion_valid);
      rows.push_back(ToTrackRow(r, t));
    }
  }
  TrackEvaluationOptions options;
  options.settle_s = 60.0;
  const TrackEvaluation e = EvaluateTracks(truth, rows, options);
  ASSERT_EQ(e.targets.size(), 1u);
  const TargetEvaluation& t = e.targets[0];
  // The largest errors from 60 s after acquisition on, of the rows that follow the coaster.
  double course_max_deg = 0.0, speed_max_kn = 0.0;
  for (const TrackRow& row : rows) {
    const TruthTarget& target = truth[static_cast<size_t>(row.frame)].targets[0];
    if (row.state != "tracking" || row.time_s < t.first_track_s + options.settle_s ||
        std::find(t.ids.begin(), t.ids.end(), row.id) == t.ids.end() ||
        std::hypot(row.x_m - target.position_m.x(), row.z_m - target.position_m.z()) > 200.0) {
      continue;
    }
    course_max_deg = std::max(course_max_deg,
                              std::abs(std::remainder(row.course_deg - target.course_deg, 360.0)));
    speed_max_kn = std::max(speed_max_kn, std::abs(row.speed_kn - target.speed_kn));
  }
  std::printf(
      "turning at 3 deg/s, own motion from nav.nmea: heading error at most %.2f deg; coaster at "
      "%.0f-%.0f m, tracked after %.1f s; %d frames from 60 s after acquisition: course %.2f deg "
      "RMS (%.2f at most), speed %.2f kn RMS (%.2f at most); all frames tracked: %.2f deg, %.2f "
      "kn RMS; ID switches %d\n",
      heading_error_max_deg, truth.back().targets[0].range_m, truth.front().targets[0].range_m,
      t.time_to_track_s, t.settled.frames, t.settled.course_error_rms_deg, course_max_deg,
      t.settled.speed_error_rms_kn, speed_max_kn, t.all.course_error_rms_deg,
      t.all.speed_error_rms_kn, t.id_switches);
  EXPECT_LT(heading_error_max_deg, 0.5);
  EXPECT_LE(t.time_to_track_s, 3.0);
  EXPECT_EQ(t.id_switches, 0);
  ASSERT_GE(t.settled.frames, 50);  // 60 s after acquisition to the end, 10 frames a second
  EXPECT_LT(course_max_deg, 3.0);
  EXPECT_LT(t.settled.course_error_rms_deg, 3.0);
  EXPECT_LT(speed_max_kn, 0.5);
  EXPECT_LT(t.settled.speed_error_rms_kn, 0.5);
}

}  // namespace
}  // namespace lookout
