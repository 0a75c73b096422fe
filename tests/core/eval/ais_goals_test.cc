// Issue 18's AIS association figure: right in at least 99 % of frames 10 s after acquisition,
// no wrong association, including two AIS ships 200 m apart on near bearings. The scenarios
// are rendered, their nav.nmea simulated, processed with own ship and AIS from the navigation
// stream only, and each camera target's identity scored against the truth's MMSI.
#include "core/io/nav_log.h"
#include "core/io/truth_file.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/nav_stream.h"
#include "core/sim/scenario.h"
#include "core/util/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "rendered_scenario.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

struct AssociationScore {
  long scored = 0, right = 0, wrong = 0, unfused = 0;  // target-frames from 10 s on
  long wrong_ever = 0;                                 // over all frames
  long camera_only_right = 0, camera_only_frames = 0;  // targets on ships without AIS
  // Unfused target-frames on a ship whose station another target on it holds: a duplicate
  // track (issue 20's), which one-to-one fusion rightly leaves out; not scored.
  long duplicate = 0;
  double share() const { return scored > 0 ? static_cast<double>(right) / scored : 0.0; }
};

struct TruthShip {
  Eigen::Vector2d xz_m;
  double length_m = 0.0;
  uint32_t mmsi = 0;
};

Scenario LoadScenarioFile(const std::string& name) {
  const std::string path = std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/" + name;
  return ParseScenario(ReadTextFile(path, "scenario"), path);
}

// The scenario with an AIS class A station on every vessel that has none (buoys and piers
// excepted), for scoring the association on scenes written without AIS: each ship's own
// station must win over its neighbours'.
Scenario WithAisOnEveryShip(Scenario scenario) {
  uint32_t mmsi = 211990001;
  for (TargetSpec& t : scenario.targets) {
    if (t.fixed() || t.ais) continue;
    AisSpec ais;
    ais.mmsi = mmsi++;
    ais.name = "SHIP " + std::to_string(ais.mmsi % 100);
    t.ais = ais;
  }
  return scenario;
}

AssociationScore ScoreScenario(const std::string& name, const Scenario& scenario) {
  const std::string& path = scenario.source_file;
  const StereoSimulator simulator(scenario);
  const testing::RenderedScenario rendered =
      testing::RenderScenario(simulator, scenario.duration_s, "ais_goals", true);
  const std::vector<StereoFrame>& frames = rendered.frames;
  const std::vector<Attitude>& attitudes = rendered.attitudes;
  const NavLog& log = rendered.nav;
  // The truth's ships per frame, with their MMSI (0: none).
  std::vector<std::vector<TruthShip>> ships;
  for (const TruthFrame& frame : rendered.truth) {
    std::vector<TruthShip>& in_frame = ships.emplace_back();
    for (const TruthTarget& t : frame.targets) {
      in_frame.push_back(
          {Eigen::Vector2d(t.position_m.x(), t.position_m.z()), t.length_m, t.mmsi.value_or(0u)});
    }
  }
  EXPECT_EQ(log.bad_lines, 0);

  OwnShipSetup setup;
  setup.attitude = AttitudeFrom::kTruth;
  const std::unique_ptr<FrameAnalyzer> analyzer =
      MakePipelineAnalyzer(ScenarioRig(scenario), nullptr,
                           NavOwnShip(log, "nav.nmea", TruthOwnShip({}, attitudes, setup)), path);
  AssociationScore score;
  std::map<int, double> tracked_since;   // by target number (one life: first_seen_s)
  std::map<uint32_t, double> ais_since;  // first frame each station was in the picture
  for (size_t f = 0; f < frames.size(); ++f) {
    const FrameResult r = analyzer->Analyze(frames[f]);
    for (const AisContact& c : r.ais) ais_since.try_emplace(c.mmsi, r.time_s);
    // The ship a target lies on: nearest within the evaluation's gate (max(60 m, 8 % of range)
    // plus half a length, eval/track_association).
    const auto ship_under = [&](const Target& t) {
      const TruthShip* on = nullptr;
      double best = INFINITY;
      for (const TruthShip& s : ships[f]) {
        const double d = (s.xz_m - t.xz_m).norm();
        if (d < std::max(60.0, 0.08 * s.xz_m.norm()) + 0.5 * s.length_m && d < best) {
          best = d;
          on = &s;
        }
      }
      return on;
    };
    std::set<uint32_t> held_right;  // stations fused with a target on their own ship
    for (size_t i = 0; i < r.targets.size(); ++i) {
      const TruthShip* on = ship_under(r.targets[i]);
      const TargetIdentity& id = r.identities.at(i);
      if (on && id.source == TargetSource::kFused && id.mmsi == on->mmsi)
        held_right.insert(id.mmsi);
    }
    for (size_t i = 0; i < r.targets.size(); ++i) {
      const Target& t = r.targets[i];
      const TargetIdentity& id = r.identities.at(i);
      EXPECT_EQ(id.target_id, t.id);
      if (t.state != TrackState::kTracking) continue;
      tracked_since.try_emplace(t.id, t.first_seen_s);
      const TruthShip* on = ship_under(t);
      if (on == nullptr) continue;
      const bool fused = id.source == TargetSource::kFused;
      if (fused && id.mmsi != on->mmsi) ++score.wrong_ever;
      if (on->mmsi == 0) {
        ++score.camera_only_frames;
        if (!fused) ++score.camera_only_right;
        continue;
      }
      // Acquisition: the camera target tracked and the station heard, whichever came last.
      const auto heard = ais_since.find(on->mmsi);
      if (heard == ais_since.end()) continue;
      if (r.time_s < std::max(t.first_seen_s, heard->second) + 10.0) continue;
      if (!fused && held_right.count(on->mmsi) > 0) {
        ++score.duplicate;
        continue;
      }
      ++score.scored;
      if (!fused) {
        ++score.unfused;
      } else if (id.mmsi == on->mmsi) {
        ++score.right;
      } else {
        ++score.wrong;
      }
    }
    if (f + 1 == frames.size()) {
      const AisResiduals& res = r.ais_residuals;
      std::printf(
          "%s: %zu frames; AIS-ship target-frames from 10 s after acquisition %ld: right %ld "
          "(%.2f %%), unfused %ld, wrong %ld (duplicates of a fused target, not scored: %ld); "
          "wrong over all frames %ld; no-AIS ship frames %ld, left camera-only %ld; residuals "
          "range %+.2f %% s.d. %.2f %%, bearing %+.3f deg s.d. %.3f deg (%ld)\n",
          name.c_str(), frames.size(), score.scored, score.right, 100.0 * score.share(),
          score.unfused, score.wrong, score.duplicate, score.wrong_ever, score.camera_only_frames,
          score.camera_only_right, res.range_pct.mean, res.range_pct.sd(), res.bearing_deg.mean,
          res.bearing_deg.sd(), res.range_pct.count);
    }
  }
  return score;
}

AssociationScore ScoreScenario(const std::string& name) {
  return ScoreScenario(name, LoadScenarioFile(name));
}

TEST(AisGoals, TwoAisShips200mApartOnNearBearings) {
  const AssociationScore s = ScoreScenario("nav/ais_pair.yaml");
  EXPECT_GE(s.scored, 250);  // both ships, from about 13 s to 30 s
  EXPECT_GE(s.share(), 0.99);
  EXPECT_EQ(s.wrong_ever, 0);
  EXPECT_GT(s.camera_only_frames, 100);  // the fishing boat
  EXPECT_EQ(s.camera_only_right, s.camera_only_frames);
}

TEST(AisGoals, Demo) {
  const AssociationScore s = ScoreScenario("demo.yaml");
  EXPECT_GE(s.scored, 100);
  EXPECT_GE(s.share(), 0.99);
  EXPECT_EQ(s.wrong_ever, 0);
  EXPECT_EQ(s.camera_only_right, s.camera_only_frames);  // the fishing boat and the buoy
}

TEST(AisGoals, ClassBStationsReportingEvery30s) {
  // Class B positions dead-reckoned for up to 30 s; the fishing boat without AIS crosses the
  // motor yacht's bearing 150 m beyond it.
  const AssociationScore s = ScoreScenario("nav/class_b.yaml");
  EXPECT_GE(s.scored, 300);
  EXPECT_GE(s.share(), 0.99);
  EXPECT_EQ(s.wrong_ever, 0);
  EXPECT_GT(s.camera_only_frames, 150);  // the fishing boat
  EXPECT_EQ(s.camera_only_right, s.camera_only_frames);
}

// The suite's scenes with a station on every ship, cut to their first 40 s: the crowded
// five_ships and overtaking (a tanker and its overtaker on near bearings, whose duplicates
// are issue 20's). DISABLED_SuiteInFull runs all of them in full (by hand, for the note).
void ExpectNoWrongAssociation(const std::string& scene, double duration_s) {
  Scenario scenario = WithAisOnEveryShip(LoadScenarioFile("suite/" + scene + ".yaml"));
  if (duration_s > 0.0) scenario.duration_s = duration_s;
  const AssociationScore s = ScoreScenario(scene, scenario);
  EXPECT_GE(s.scored, 100) << scene;
  EXPECT_GE(s.share(), 0.99) << scene;
  EXPECT_EQ(s.wrong_ever, 0) << scene;
}

TEST(AisGoals, SuiteWithAisOnEveryShip) {
  ExpectNoWrongAssociation("five_ships", 40.0);
  ExpectNoWrongAssociation("overtaking", 40.0);
}

TEST(AisGoals, DISABLED_SuiteInFull) {
  for (const char* scene : {"crossing_give_way", "five_ships", "head_on", "heavy_glitter",
                            "large_ship_1km", "overtaking", "roll_pitch", "speedboat"}) {
    ExpectNoWrongAssociation(scene, 0.0);
  }
}

}  // namespace
}  // namespace lookout
