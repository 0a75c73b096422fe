// The tracking issue's goals on the evaluation suite (resources/scenarios/suite), rendered,
// processed and scored in-process. The clips are cut to keep CI short; the full 90 s runs are
// scripts/evaluate-suite.sh.
#include "core/eval/track_evaluation.h"
#include "core/horizon/hull_points.h"
#include "core/io/truth_file.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/pipeline/track_rows.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/yaml_fields.h"

#include <cstdlib>
#include <memory>

#include "rendered_scenario.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

struct RunOptions {
  std::string folder = "suite";  // under resources/scenarios
  bool truth_attitude = true;    // else measured from the images (sea-sky line)
};

// Renders a scenario cut to `duration_s` at `fps`, runs the pipeline with the truth's own
// speed and attitude (or the attitude from the images, with the rig's hull points when it has
// them), and scores the tracks.
TrackEvaluation RunScenario(const std::string& name, double duration_s, double fps,
                            const RunOptions& run = {}) {
  const std::string path =
      std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/" + run.folder + "/" + name + ".yaml";
  Scenario scenario = ParseScenario(ReadTextFile(path, "scenario"), path);
  scenario.duration_s = duration_s;
  scenario.fps = fps;
  const StereoSimulator simulator(scenario);
  const testing::RenderedScenario rendered =
      testing::RenderScenario(simulator, duration_s, "suite_" + name, false);
  const std::vector<TruthFrame>& truth = rendered.truth;
  const StereoRig rig = ScenarioRig(scenario);
  std::unique_ptr<HullPointTracker> hull;
  if (!rig.hull_points.empty()) {
    hull = std::make_unique<HullPointTracker>(rig, HullTemplates{simulator.RenderHullTemplates()});
  }
  OwnShipSetup own_ship;
  if (run.truth_attitude) own_ship.attitude = AttitudeFrom::kTruth;
  const std::unique_ptr<FrameAnalyzer> analyzer = MakePipelineAnalyzer(
      rig, std::move(hull), TruthOwnShip(truth, rendered.attitudes, own_ship), path);
  std::vector<TrackRow> rows;
  for (const StereoFrame& frame : rendered.frames) {
    const FrameResult r = analyzer->Analyze(frame);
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

// Issue 20's duplicate goal: at most 1 % of frames with two tracks on one ship, none for
// longer than 2 s.
void ExpectOneTargetPerShip(const TrackEvaluation& e) {
  EXPECT_LE(e.duplicates.frame_share, 0.01);
  EXPECT_LE(e.duplicates.longest_s, 2.0) << e.duplicates.longest_target;
}

TEST(SuiteGoals, FiveShipsAllTrackedWithin3sWithoutSwitches) {
  const TrackEvaluation e = RunScenario("five_ships", 20.0, 10.0);
  ExpectEveryShipTrackedWithin3sNoSwitches(e);
  // The ferry and the crossing cargo ship were split into bow and stern for up to 37 s.
  ExpectOneTargetPerShip(e);
  EXPECT_EQ(e.missed_targets, 0);
  for (const TargetEvaluation& t : e.targets) {
    // Range within the stereo error of this rig at its range (at most 5 % to 3 km).
    EXPECT_LT(t.all.range_error_rms_percent, 5.0) << t.name;
  }
}

// Issue 20 on resources/scenarios/ships, cut to 15 s at 5 fps: a 400 m VLCC, a 250 m container
// ship and a 150 m cargo ship crossing at 1.7-2.9 km, each one target, and no track on a ship
// that is another's (IDP; IDF1 needs the full run, as the first seconds are acquiring).
TEST(ShipGoals, LongShipsCrossingAreOneTargetEach) {
  const TrackEvaluation e = RunScenario("long_crossing", 15.0, 5.0, {"ships", true});
  ExpectEveryShipTrackedWithin3sNoSwitches(e);
  ExpectOneTargetPerShip(e);
  EXPECT_GE(e.identity.idp, 0.95);
  for (const TargetEvaluation& t : e.targets) EXPECT_EQ(t.tracks_on.size(), 1u) << t.name;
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

// Issue 5: with roll 10 deg / 8 s and pitch 5 deg / 12 s (Fig. 7-15) and the attitude from
// the sea-sky line, a crossing ship's position RMSE within 1.3x that of the same scene still.
TEST(MotionGoals, RollingShipTracksAsWellAsAStillOne) {
  const RunOptions images{"motion", false};
  const TrackEvaluation rolling = RunScenario("crossing_rolling", 20.0, 5.0, images);
  const TrackEvaluation still = RunScenario("crossing_still", 20.0, 5.0, images);
  ASSERT_EQ(rolling.targets.size(), 1u);
  ASSERT_EQ(still.targets.size(), 1u);
  ExpectEveryShipTrackedWithin3sNoSwitches(rolling);
  const double ratio =
      rolling.targets[0].all.position_rmse_m / still.targets[0].all.position_rmse_m;
  std::printf(
      "crossing at 1.5 km, attitude from the sea-sky line: position RMSE rolling %.1f m, "
      "still %.1f m, ratio %.2f\n",
      rolling.targets[0].all.position_rmse_m, still.targets[0].all.position_rmse_m, ratio);
  EXPECT_LT(ratio, 1.3);
}

// Issue 5: 0.05 deg per-frame camera vibration taken out by the hull points: the range error
// of a ship 2 km ahead within 1.5x of the vibration-free scene's.
TEST(MotionGoals, HullPointsTakeOutCameraVibration) {
  const RunOptions images{"motion", false};
  const TrackEvaluation shaken = RunScenario("vibration_hull", 15.0, 5.0, images);
  const TrackEvaluation calm = RunScenario("vibration_none", 15.0, 5.0, images);
  ASSERT_EQ(shaken.targets.size(), 1u);
  ASSERT_EQ(calm.targets.size(), 1u);
  ExpectEveryShipTrackedWithin3sNoSwitches(shaken);
  const double ratio =
      shaken.targets[0].all.range_error_rms_percent / calm.targets[0].all.range_error_rms_percent;
  std::printf(
      "cargo 2 km ahead: range error with 0.05 deg vibration and hull points %.2f %%, "
      "without vibration %.2f %%, ratio %.2f\n",
      shaken.targets[0].all.range_error_rms_percent, calm.targets[0].all.range_error_rms_percent,
      ratio);
  EXPECT_LT(ratio, 1.5);
}

}  // namespace
}  // namespace lookout
