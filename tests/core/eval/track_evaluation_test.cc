// EvaluateTracks on constructed truth and constructed tracks whose errors are known by
// construction: each test builds the error in and checks that exactly it comes out.
#include "core/eval/track_evaluation.h"

#include "core/util/check.h"

#include <cmath>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lookout {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kKnot = 1852.0 / 3600.0;  // m/s, written out: the test's own arithmetic
constexpr double kFps = 10.0;

// A target on a straight course over ground; the world moves with own ship along +Z.
struct Mover {
  std::string name;
  double x0_m = 0.0, z0_m = 1000.0;
  double course_deg = 0.0, speed_kn = 0.0;
  double length_m = 100.0;
  double visible_from_s = 0.0, visible_to_s = 1e9;  // left view visible in between
};

std::vector<TruthFrame> Truth(const std::vector<Mover>& movers, double duration_s,
                              double own_speed_kn) {
  std::vector<TruthFrame> frames;
  for (int f = 0; f < static_cast<int>(std::lround(duration_s * kFps)); ++f) {
    TruthFrame frame;
    frame.frame = f;
    frame.time_s = f / kFps;
    frame.own_speed_kn = own_speed_kn;
    for (const Mover& m : movers) {
      const double c = m.course_deg * M_PI / 180.0, t = frame.time_s;
      TruthTarget target;
      target.name = m.name;
      target.type = "cargo";
      target.length_m = m.length_m;
      target.position_m = {m.x0_m + m.speed_kn * kKnot * std::sin(c) * t, 0.0,
                           m.z0_m + (m.speed_kn * std::cos(c) - own_speed_kn) * kKnot * t};
      target.range_m = std::hypot(target.position_m.x(), target.position_m.z());
      target.bearing_deg = std::atan2(target.position_m.x(), target.position_m.z()) * 180 / M_PI;
      target.course_deg = m.course_deg;
      target.speed_kn = m.speed_kn;
      const bool seen = t >= m.visible_from_s && t < m.visible_to_s;
      target.left.state = target.right.state =
          seen ? TruthViewState::kVisible : TruthViewState::kHidden;
      frame.targets.push_back(target);
    }
    frames.push_back(frame);
  }
  return frames;
}

// A track row exactly on truth target `t` of `frame` (CPA unknown), for tests to spoil.
TrackRow RowOn(const TruthFrame& frame, size_t t, int id, const std::string& state = "tracking") {
  const TruthTarget& target = frame.targets[t];
  TrackRow row;
  row.frame = frame.frame;
  row.time_s = frame.time_s;
  row.id = id;
  row.state = state;
  row.x_m = target.position_m.x();
  row.z_m = target.position_m.z();
  row.range_m = target.range_m;
  row.bearing_deg = target.bearing_deg;
  row.course_deg = target.course_deg;
  row.speed_kn = target.speed_kn;
  row.cpa_m = row.tcpa_s = std::nan("");
  row.length_m = target.length_m;
  row.confidence = 1.0;
  return row;
}

// One row per frame on target `t` for frames [first, last), changed by `spoil`.
void AddTrack(const std::vector<TruthFrame>& truth, size_t t, int id, int first, int last,
              std::vector<TrackRow>* rows, const std::function<void(TrackRow*)>& spoil = {}) {
  for (int f = first; f < last; ++f) {
    TrackRow row = RowOn(truth[f], t, id);
    if (spoil) spoil(&row);
    rows->push_back(row);
  }
}

TEST(EvaluateTracks, ConstantOffsetGivesItsRmse) {
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 20, 10);
  std::vector<TrackRow> rows;
  // 12 m to starboard and 16 m ahead of the truth: 20 m off in every frame.
  AddTrack(truth, 0, 4, 0, 200, &rows, [](TrackRow* r) {
    r->x_m += 12.0;
    r->z_m += 16.0;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  ASSERT_EQ(e.targets.size(), 1u);
  const TargetEvaluation& ferry = e.targets[0];
  EXPECT_EQ(ferry.name, "ferry");
  EXPECT_EQ(ferry.all.frames, 200);
  EXPECT_NEAR(ferry.all.position_rmse_m, 20.0, 1e-9);
  EXPECT_NEAR(ferry.all.range_error_rms_percent, 0.0, 1e-12);  // range field left exact
  EXPECT_NEAR(ferry.all.course_error_rms_deg, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(ferry.time_to_track_s, 0.0);
  EXPECT_THAT(ferry.ids, ElementsAre(4));
  EXPECT_EQ(e.id_switches, 0);
  EXPECT_TRUE(e.false_track_ids.empty());
  EXPECT_EQ(e.missed_targets, 0);
  EXPECT_NEAR(e.duration_s, 20.0, 1e-9);
}

TEST(EvaluateTracks, RangeErrorIsRmsPercent) {
  const auto truth = Truth({{"a", 0, 2000, 0, 0}}, 10, 0);  // still: range 2000 m throughout
  std::vector<TrackRow> rows;
  // +3 % in the first half, -4 % in the second: RMS sqrt((9 + 16) / 2) = 3.5355 %.
  AddTrack(truth, 0, 1, 0, 50, &rows, [](TrackRow* r) { r->range_m = 2060.0; });
  AddTrack(truth, 0, 1, 50, 100, &rows, [](TrackRow* r) { r->range_m = 1920.0; });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_NEAR(e.targets[0].all.range_error_rms_percent, std::sqrt(12.5), 1e-9);
}

TEST(EvaluateTracks, IdChangeWhileVisibleIsOneSwitch) {
  const auto truth = Truth({{"tanker", 500, 1800, 200, 10}}, 20, 12);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 100, &rows);
  AddTrack(truth, 0, 8, 100, 200, &rows);
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_EQ(e.targets[0].id_switches, 1);
  EXPECT_EQ(e.id_switches, 1);
  EXPECT_THAT(e.targets[0].ids, ElementsAre(3, 8));
  EXPECT_EQ(e.tracks, 2);
}

TEST(EvaluateTracks, LossAndNewNumberWhileVisibleIsASwitch) {
  // Track 3 ends, two frames with nothing, then number 5: the target never left view.
  const auto truth = Truth({{"tanker", 500, 1800, 200, 10}}, 20, 12);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 100, &rows);
  AddTrack(truth, 0, 5, 102, 200, &rows);
  EXPECT_EQ(EvaluateTracks(truth, rows, {}).id_switches, 1);
}

TEST(EvaluateTracks, NewNumberAfterTheTargetWasHiddenIsNoSwitch) {
  Mover m{"tanker", 500, 1800, 200, 10};
  m.visible_to_s = 8.0;
  auto truth = Truth({m}, 20, 12);
  for (size_t f = 120; f < truth.size(); ++f)
    truth[f].targets[0].left.state = TruthViewState::kVisible;
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 80, &rows);     // tracked while visible, lost when hidden
  AddTrack(truth, 0, 6, 125, 200, &rows);  // a new number once it reappears
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_EQ(e.id_switches, 0);
  EXPECT_THAT(e.targets[0].ids, ElementsAre(3, 6));
}

TEST(EvaluateTracks, TrackOnNothingIsFalse) {
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 30, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 300, &rows);
  // Glitter ahead at 600 m, far from the ferry, tracked for 4 s.
  AddTrack(truth, 0, 7, 50, 90, &rows, [](TrackRow* r) {
    r->x_m = 20.0;
    r->z_m = 600.0;
  });
  // Two tracking frames only: below false_track_min_frames (3), not counted.
  AddTrack(truth, 0, 9, 200, 202, &rows, [](TrackRow* r) {
    r->x_m = -400.0;
    r->z_m = 500.0;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_THAT(e.false_track_ids, ElementsAre(7));
  EXPECT_NEAR(e.false_tracks_per_min, 1.0 / 0.5, 1e-9);  // one in 30 s
  EXPECT_THAT(e.targets[0].ids, ElementsAre(1));
  EXPECT_EQ(e.targets[0].all.frames, 300);
}

TEST(EvaluateTracks, CourseBiasAndSpeedErrorAfterSettling) {
  // 90 s on a ship crossing at 2 km; the track's course is 3° off and its speed 1.2 kn high
  // from the start, plus a wild course in the first 10 s that settling must leave out.
  const auto truth = Truth({{"crosser", -1200, 2000, 100, 15}}, 90, 12);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 2, 0, 900, &rows, [](TrackRow* r) {
    r->course_deg += r->time_s < 10.0 ? 40.0 : 3.0;
    r->speed_kn += 1.2;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  const TargetEvaluation& t = e.targets[0];
  EXPECT_EQ(t.settled.frames, 300);  // 60 s .. 90 s
  EXPECT_NEAR(t.settled.course_error_rms_deg, 3.0, 1e-9);
  EXPECT_NEAR(t.settled.speed_error_rms_kn, 1.2, 1e-9);
  // Over all frames the first 10 s weigh in: sqrt((100 · 1600 + 800 · 9) / 900).
  EXPECT_NEAR(t.all.course_error_rms_deg, std::sqrt((100 * 1600.0 + 800 * 9.0) / 900.0), 1e-9);
}

TEST(EvaluateTracks, CourseErrorWrapsAroundNorth) {
  const auto truth = Truth({{"north", 800, 1500, 359, 10}}, 5, 0);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 50, &rows, [](TrackRow* r) { r->course_deg = 1.0; });
  EXPECT_NEAR(EvaluateTracks(truth, rows, {}).targets[0].all.course_error_rms_deg, 2.0, 1e-9);
}

TEST(EvaluateTracks, TooShortForSettlingIsUnknown) {
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 30, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 300, &rows);
  const TargetEvaluation t = EvaluateTracks(truth, rows, {}).targets[0];
  EXPECT_EQ(t.settled.frames, 0);
  EXPECT_TRUE(std::isnan(t.settled.course_error_rms_deg));
  EXPECT_TRUE(std::isnan(t.settled.speed_error_rms_kn));
  EXPECT_TRUE(std::isnan(t.settled.position_rmse_m));
  EXPECT_EQ(t.all.frames, 300);
}

// Own ship at 10 kn; a ship 1000 m to starboard, 2000 m ahead, steaming west (270°) at 10 kn.
// Relative velocity (-10, -10) kn, along (-1, -1)/√2: CPA = |1000 · -1 - 2000 · -1| / √2
// = 707.107 m, the same at every point of the line.
TEST(TruthCpaM, HandComputedCrossing) {
  const auto truth = Truth({{"crosser", 1000, 2000, 270, 10}}, 10, 10);
  EXPECT_NEAR(TruthCpaM(truth[0].targets[0], 10.0), 1000.0 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(TruthCpaM(truth[99].targets[0], 10.0), 1000.0 / std::sqrt(2.0), 1e-6);
  // Keeping station with us (same course and speed): the range now.
  const auto escort = Truth({{"escort", 300, 400, 0, 10}}, 1, 10);
  EXPECT_NEAR(TruthCpaM(escort[0].targets[0], 10.0), 500.0, 1e-9);
  // Dead ahead, stopped: it comes straight at us, CPA 0.
  const auto buoy = Truth({{"buoy", 0, 900, 0, 0}}, 1, 10);
  EXPECT_NEAR(TruthCpaM(buoy[0].targets[0], 10.0), 0.0, 1e-9);
}

TEST(EvaluateTracks, CpaErrorOfAHandComputedEncounter) {
  const auto truth = Truth({{"crosser", 1000, 2000, 270, 10}}, 70, 10);
  std::vector<TrackRow> rows;
  // The track says 100 m more than the true 707.107 m until 65 s, then 50 m less.
  AddTrack(truth, 0, 1, 0, 700, &rows, [](TrackRow* r) {
    r->cpa_m = 1000.0 / std::sqrt(2.0) + (r->time_s < 65.0 ? 100.0 : -50.0);
  });
  const TargetEvaluation t = EvaluateTracks(truth, rows, {}).targets[0];
  // Settled frames 60.0 .. 69.9 s: 50 at +100, 50 at -50: RMS sqrt((10000 + 2500) / 2).
  EXPECT_EQ(t.settled.frames, 100);
  EXPECT_NEAR(t.settled.cpa_error_rms_m, std::sqrt(6250.0), 1e-6);
}

TEST(EvaluateTracks, TimeToFirstTrackCountsFromVisibility) {
  Mover m{"late", 600, 2500, 180, 8};
  m.visible_from_s = 2.0;
  const auto truth = Truth({m}, 20, 10);
  std::vector<TrackRow> rows;
  // Acquiring from 2.5 s, tracking from 4.5 s.
  for (int f = 25; f < 200; ++f)
    rows.push_back(RowOn(truth[f], 0, 1, f < 45 ? "acquiring" : "tracking"));
  const TargetEvaluation t = EvaluateTracks(truth, rows, {}).targets[0];
  EXPECT_NEAR(t.first_visible_s, 2.0, 1e-9);
  EXPECT_NEAR(t.first_track_s, 4.5, 1e-9);
  EXPECT_NEAR(t.time_to_track_s, 2.5, 1e-9);
  EXPECT_NEAR(t.visible_s, 18.0, 1e-9);
  EXPECT_NEAR(t.tracked_s, 15.5, 1e-9);
  EXPECT_EQ(t.all.frames, 155);  // tracking frames only
}

TEST(EvaluateTracks, MissedTargetsAndTheScoringRange) {
  Mover brief{"brief", -200, 800, 0, 5};
  brief.visible_to_s = 2.0;  // visible 2 s: too short to count as missed
  const auto truth = Truth({{"seen", 300, 1200, 0, 5}, brief, {"far", 0, 3500, 0, 12}}, 10, 5);
  const TrackEvaluation e = EvaluateTracks(truth, {}, {});
  EXPECT_TRUE(e.targets[0].missed);
  EXPECT_FALSE(e.targets[1].missed);
  EXPECT_NEAR(e.targets[1].visible_s, 2.0, 1e-9);
  EXPECT_FALSE(e.targets[2].missed);  // beyond 3 km: not scored
  EXPECT_DOUBLE_EQ(e.targets[2].visible_s, 0.0);
  EXPECT_TRUE(std::isnan(e.targets[2].first_visible_s));
  EXPECT_EQ(e.missed_targets, 1);
  TrackEvaluationOptions wider;
  wider.max_range_m = 4000.0;
  EXPECT_EQ(EvaluateTracks(truth, {}, wider).missed_targets, 2);
}

TEST(EvaluateTracks, ReusedNumberIsTwoTracks) {
  const auto truth = Truth({{"a", -500, 1000, 90, 10}, {"b", 800, 2500, 270, 10}}, 20, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 80, &rows);
  AddTrack(truth, 1, 1, 90, 200, &rows);  // number 1 dropped, then given to b
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_EQ(e.tracks, 2);
  EXPECT_TRUE(e.false_track_ids.empty());
  EXPECT_THAT(e.targets[0].ids, ElementsAre(1));
  EXPECT_THAT(e.targets[1].ids, ElementsAre(1));
  EXPECT_EQ(e.targets[1].all.frames, 110);
}

TEST(EvaluateTracks, GateGrowsWithRangeAndLength) {
  AssociationGate gate;
  TruthTarget boat;
  boat.length_m = 20.0;
  boat.range_m = 500.0;
  EXPECT_DOUBLE_EQ(gate.RadiusM(boat), 60.0 + 10.0);  // the floor
  boat.range_m = 2500.0;
  EXPECT_DOUBLE_EQ(gate.RadiusM(boat), 200.0 + 10.0);  // 8 % of the range
  // A track 150 m off a boat at 1 km (gate 90 m) is on nothing; at 2.5 km it is on it.
  for (double z : {1000.0, 2500.0}) {
    const auto truth = Truth({{"boat", 0, z, 0, 0, 20}}, 5, 0);
    std::vector<TrackRow> rows;
    AddTrack(truth, 0, 1, 0, 50, &rows, [](TrackRow* r) { r->x_m += 150.0; });
    EXPECT_EQ(EvaluateTracks(truth, rows, {}).false_track_ids.size(), z < 2000.0 ? 1u : 0u) << z;
  }
}

TEST(EvaluateTracks, TwoTracksOnOneShipOneIsFalse) {
  // Per frame one track per target: a duplicate track just behind the true one is false.
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 10, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 100, &rows);
  AddTrack(truth, 0, 2, 0, 100, &rows, [](TrackRow* r) { r->z_m += 30.0; });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_THAT(e.false_track_ids, ElementsAre(2));
  EXPECT_NEAR(e.targets[0].all.position_rmse_m, 0.0, 1e-9);
}

TEST(EvaluateTracks, RowsOfAnotherRecordingAreAnError) {
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 1, 10);
  TrackRow row = RowOn(truth[0], 0, 1);
  row.frame = 512;
  try {
    EvaluateTracks(truth, {row}, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame 512"));
    EXPECT_THAT(e.what(), HasSubstr("another recording"));
  }
}

TEST(TrackEvaluationOptions, CheckNamesTheField) {
  TrackEvaluationOptions options;
  options.max_range_m = 10.0;
  try {
    options.Check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_range_m"));
  }
  options = {};
  options.gate.range_share = 2.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
