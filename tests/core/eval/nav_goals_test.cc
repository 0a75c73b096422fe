// Issue 18's measured figure: own ship turning at 3 deg/s at 10 kn, own motion from the
// simulated NMEA (nav.nmea: HDT, ROT, RMC, VTG, GGA), not from the truth; a ship 1.5 km off,
// its true course within 3 deg and speed within 0.5 kn 60 s after acquisition. The scenario
// (resources/scenarios/nav/turning.yaml) is rendered, processed and scored in-process, cut to
// 70 s.
#include "core/bridge/bridge_reporter.h"
#include "core/eval/track_evaluation.h"
#include "core/geometry/error_model.h"
#include "core/io/nav_log.h"
#include "core/io/truth_file.h"
#include "core/nav/geodesy.h"
#include "core/nav/nmea_decode.h"
#include "core/pipeline/bridge_link.h"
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
#include <memory>
#include <variant>

#include "rendered_scenario.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

// One TLL as the bridge gets it: its position's distance from the truth, and the range of the
// target it came from.
struct TllCheck {
  int id = 0;
  double time_s = 0.0;
  double error_m = 0.0;
  double range_m = 0.0;
};

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

TEST(NavGoals, TrueMotionWhileTurningFromTheNavigationStream) {
  const std::string path =
      std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/nav/turning.yaml";
  Scenario scenario = ParseScenario(ReadTextFile(path, "scenario"), path);
  scenario.duration_s = 70.0;  // acquisition in the first seconds, then 60 s and some
  const StereoSimulator simulator(scenario);
  const testing::RenderedScenario rendered =
      testing::RenderScenario(simulator, scenario.duration_s, "nav_goals", true);
  const std::vector<StereoFrame>& frames = rendered.frames;
  const std::vector<TruthFrame>& truth = rendered.truth;
  const std::vector<Attitude>& attitudes = rendered.attitudes;
  const NavLog& log = rendered.nav;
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
  BridgeReportOptions bridge;
  bridge.tll = true;
  bridge.alerts = false;  // TTM and TLL only
  BridgeReporter reporter(bridge);
  std::vector<TllCheck> tlls;
  int tll_utc_missing = 0;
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
    // The TLLs the bridge gets, decoded again, against the coaster's true position on the globe
    // (truth's own position and heading, and the coaster's place in the world frame).
    for (const std::string& line :
         reporter.Update(r.time_s, r.targets, {}, {}, BridgeFix(r.own_ship))) {
      const NmeaDecoded decoded = DecodeNmeaLine(line);
      ASSERT_TRUE(decoded.ok()) << line << ": " << decoded.message;
      const auto* tll = std::get_if<TllData>(&decoded.data);
      if (!tll) continue;
      if (!tll->utc) ++tll_utc_missing;
      const auto target = std::find_if(r.targets.begin(), r.targets.end(),
                                       [&](const Target& t) { return t.id == tll->number; });
      ASSERT_NE(target, r.targets.end()) << line;
      const TruthFrame& tf = truth[f];
      const Eigen::Vector3d& p = tf.targets[0].position_m;
      const LatLon true_position = LatLonFromWorld(LatLon{*tf.own_lat_deg, *tf.own_lon_deg},
                                                   *tf.own_heading_deg, {p.x(), p.z()});
      tlls.push_back({tll->number, r.time_s, RangeBearingTo(true_position, tll->position).range_m,
                      target->range_m});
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
  // TLL positions from 60 s after acquisition against the truth's hull centre (waterline
  // amidships): within the error model's range error, Eq. (4-12) at the dissertation's 0.1 px.
  const double epsilon =
      MatchingErrorNormalized(0.1, scenario.rig.camera.width_px, scenario.rig.camera.hfov_deg);
  std::vector<double> errors, ratios;
  for (const TllCheck& c : tlls) {
    if (c.time_s < t.first_track_s + options.settle_s ||
        std::find(t.ids.begin(), t.ids.end(), c.id) == t.ids.end())
      continue;
    const double model_m =
        ApproxRelativeRangeError(c.range_m, scenario.rig.baseline_m, epsilon) * c.range_m;
    errors.push_back(c.error_m);
    ratios.push_back(c.error_m / model_m);
  }
  std::printf(
      "TLL: %zu positions from 60 s after acquisition, error %.1f m median, %.1f m at 95 %%; over "
      "the error model's range error (Eq. 4-12, 0.1 px) %.2f median, %.2f at 95 %%\n",
      errors.size(), Percentile(errors, 0.5), Percentile(errors, 0.95), Percentile(ratios, 0.5),
      Percentile(ratios, 0.95));
  EXPECT_EQ(tll_utc_missing, 0);
  ASSERT_GE(errors.size(), 5u);  // one a second
  EXPECT_LT(Percentile(ratios, 0.95), 1.0);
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
