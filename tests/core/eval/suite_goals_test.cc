// The tracking issue's goals on the evaluation suite (resources/scenarios/suite), rendered,
// processed and scored in-process. The clips are cut to keep CI short; the full 90 s runs are
// scripts/evaluate-suite.sh.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/eval/track_evaluation.h"
#include "core/io/truth_file.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/track_rows.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/yaml_fields.h"

namespace lookout {
namespace {

namespace fs = std::filesystem;

// Renders a suite scenario cut to `duration_s` at `fps`, runs the pipeline with the truth's
// attitude and own speed (until the horizon issue lands), and scores the tracks.
TrackEvaluation RunScenario(const std::string& name, double duration_s, double fps) {
  const std::string path = std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/suite/" + name + ".yaml";
  Scenario scenario = ParseScenario(ReadTextFile(path, "scenario"), path);
  scenario.duration_s = duration_s;
  scenario.fps = fps;
  const StereoSimulator simulator(scenario);
  const fs::path dir = fs::temp_directory_path() / ("lookout_suite_" + name + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string truth_path = (dir / "truth.jsonl").string();
  std::vector<StereoFrame> frames;
  {
    std::ofstream truth(truth_path);
    for (int f = 0; f < simulator.FrameCount(); ++f) {
      SimulatedFrame s = simulator.Render(f);
      truth << s.truth_json << "\n";
      frames.push_back(std::move(s.frame));
    }
  }
  const std::vector<TruthFrame> truth = ReadTruthFrames(truth_path);
  const std::vector<Attitude> attitudes = ReadTruthAttitudes(truth_path);
  fs::remove_all(dir);
  Pipeline pipeline(ScenarioRig(scenario));
  std::vector<TrackRow> rows;
  for (size_t f = 0; f < frames.size(); ++f) {
    const OwnShipState own{attitudes[f], truth[f].own_speed_kn};
    const FrameResult r = pipeline.ProcessFrame(frames[f], own, PipelineOptions{});
    for (const Target& t : r.targets) rows.push_back(ToTrackRow(r, t));
  }
  TrackEvaluationOptions options;
  options.settle_s = std::min(60.0, duration_s - 10.0);
  return EvaluateTracks(truth, rows, options);
}

void ExpectEveryShipTrackedWithin3sNoSwitches(const TrackEvaluation& e) {
  for (const TargetEvaluation& t : e.targets) {
    if (t.visible_s < 3.0) continue;
    EXPECT_LE(t.time_to_track_s, 3.0) << t.name;
    EXPECT_EQ(t.id_switches, 0) << t.name;
    EXPECT_FALSE(t.missed) << t.name;
  }
  EXPECT_EQ(e.id_switches, 0);
}

TEST(SuiteGoals, FiveShipsAllTrackedWithin3sWithoutSwitches) {
  const TrackEvaluation e = RunScenario("five_ships", 20.0, 10.0);
  ExpectEveryShipTrackedWithin3sNoSwitches(e);
  EXPECT_EQ(e.missed_targets, 0);
  for (const TargetEvaluation& t : e.targets) {
    // Range within the stereo error of this rig at its range (at most 5 % to 3 km).
    EXPECT_LT(t.all.range_error_rms_percent, 5.0) << t.name;
  }
}

TEST(SuiteGoals, HeavyGlitterGivesNoFalseTrack) {
  const TrackEvaluation e = RunScenario("heavy_glitter", 20.0, 10.0);
  ExpectEveryShipTrackedWithin3sNoSwitches(e);
  // At most one false track per 10 minutes: none in these 20 s.
  EXPECT_TRUE(e.false_track_ids.empty());
}

TEST(SuiteGoals, CrossingShipCpaAfterSettling) {
  // The give-way crossing at 2.8 -> 1.9 km, at 5 frames per second to halve the rendering.
  const TrackEvaluation e = RunScenario("crossing_give_way", 70.0, 5.0);
  ExpectEveryShipTrackedWithin3sNoSwitches(e);
  ASSERT_EQ(e.targets.size(), 1u);
  const TrackErrors& settled = e.targets[0].settled;
  ASSERT_GT(settled.frames, 0);
  // CPA within 0.1 NM for a ship at 2 km.
  EXPECT_LT(settled.cpa_error_rms_m, 185.2);
  std::printf("crossing, settled: course %.1f deg, speed %.2f kn, CPA %.0f m RMS\n",
              settled.course_error_rms_deg, settled.speed_error_rms_kn, settled.cpa_error_rms_m);
}

}  // namespace
}  // namespace lookout
