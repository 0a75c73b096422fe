// EvaluateTracks on constructed truth and constructed tracks whose errors are known by
// construction: each test builds the error in and checks that exactly it comes out.
#include "core/eval/track_evaluation.h"

#include "core/util/check.h"

#include <cmath>
#include <functional>
#include <string>

#include "constructed_truth.h"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lookout {
namespace {

using namespace testing_truth;  // NOLINT: the constructed truth's helpers

using ::testing::ElementsAre;
using ::testing::HasSubstr;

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

// Issue 20's figures. Ferry 1500 m ahead, 300 m to port (gate 120 + 50 = 170 m), and a
// neighbour on the same course 150 m to starboard of it: a row on the neighbour is inside the
// ferry's gate too, but lies on the neighbour, which is nearer.
TEST(EvaluateTracks, DuplicatesTheirShareAndLongestRun) {
  const auto truth =
      Truth({{"ferry", -300, 1500, 90, 12}, {"neighbour", -150, 1500, 90, 12}}, 20, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 200, &rows);
  AddTrack(truth, 1, 4, 0, 200, &rows);
  const auto behind = [](TrackRow* r) { r->z_m += 30.0; };
  AddTrack(truth, 0, 2, 50, 80, &rows, behind);    // 30 frames: 3.0 s
  AddTrack(truth, 0, 3, 120, 130, &rows, behind);  // 10 frames: 1.0 s
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  const TargetEvaluation& ferry = e.targets[0];
  EXPECT_EQ(ferry.scored_frames, 200);
  EXPECT_EQ(ferry.duplicate_frames, 40);
  EXPECT_NEAR(ferry.duplicate_share, 0.2, 1e-12);
  EXPECT_NEAR(ferry.longest_duplicate_s, 3.0, 1e-9);
  EXPECT_THAT(ferry.tracks_on, ElementsAre(1, 2, 3));
  EXPECT_EQ(e.targets[1].duplicate_frames, 0);
  EXPECT_THAT(e.targets[1].tracks_on, ElementsAre(4));
  // 40 of 400 target-frames, 40 of 200 frames.
  EXPECT_EQ(e.duplicates.scored_target_frames, 400);
  EXPECT_NEAR(e.duplicates.share, 0.1, 1e-12);
  EXPECT_EQ(e.duplicates.frames_with_duplicates, 40);
  EXPECT_NEAR(e.duplicates.frame_share, 0.2, 1e-12);
  EXPECT_NEAR(e.duplicates.longest_s, 3.0, 1e-9);
  EXPECT_EQ(e.duplicates.longest_target, "ferry");
  EXPECT_NEAR(e.tracks_per_target, (3 + 1) / 2.0, 1e-12);
  // CLEAR-MOT: 400 truths all matched at 0 m, the 40 duplicate rows false positives.
  EXPECT_EQ(e.clear_mot.false_positives, 40);
  EXPECT_EQ(e.clear_mot.switches, 0);
  EXPECT_NEAR(e.clear_mot.mota, 1.0 - 40.0 / 400.0, 1e-12);
  EXPECT_NEAR(e.clear_mot.motp_m, 0.0, 1e-9);
  // Identity: 400 truth and 440 hypothesis detections, IDTP 400: IDF1 = 800 / 840.
  EXPECT_EQ(e.identity.idtp, 400);
  EXPECT_NEAR(e.identity.idf1, 800.0 / 840.0, 1e-12);
}

TEST(EvaluateTracks, AFragmentOfTwoFramesIsNoTrackOnTheTarget) {
  const auto truth = Truth({{"ferry", -300, 1500, 90, 12}}, 10, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 100, &rows);
  AddTrack(truth, 0, 2, 40, 42, &rows);  // below false_track_min_frames
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_THAT(e.targets[0].tracks_on, ElementsAre(1));
  EXPECT_EQ(e.targets[0].duplicate_frames, 2);  // still two tracks on it in those frames
  EXPECT_NEAR(e.tracks_per_target, 1.0, 1e-12);
}

// Two ships far apart. a: number 1, then number 3 from frame 100 (a switch); b: number 2,
// 10 m off throughout; number 5: 20 frames on nothing. CLEAR-MOT: Σg 400, Σc 400, Σfp 20,
// Σmme 1: MOTA = 1 - 21/400; MOTP = 200 · 10 / 400 = 5 m. Identity: truth 400, hypotheses
// 420, IDTP = 100 (a with 1 or 3) + 200 (b with 2): IDF1 = 600/820, IDP 300/420, IDR 0.75.
TEST(EvaluateTracks, MotaAndIdf1OfHandMadeTracks) {
  const auto truth = Truth({{"a", -500, 1000, 90, 10}, {"b", 800, 2500, 270, 10}}, 20, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 100, &rows);
  AddTrack(truth, 0, 3, 100, 200, &rows);
  AddTrack(truth, 1, 2, 0, 200, &rows, [](TrackRow* r) { r->x_m += 10.0; });
  AddTrack(truth, 0, 5, 50, 70, &rows, [](TrackRow* r) {
    r->x_m = 20.0;
    r->z_m = 600.0;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  const ClearMot& m = e.clear_mot;
  EXPECT_EQ(m.truth, 400);
  EXPECT_EQ(m.matches, 400);
  EXPECT_EQ(m.misses, 0);
  EXPECT_EQ(m.false_positives, 20);
  EXPECT_EQ(m.switches, 1);
  EXPECT_NEAR(m.mota, 1.0 - 21.0 / 400.0, 1e-12);
  EXPECT_NEAR(m.motp_m, 5.0, 1e-9);
  const IdentityScores& id = e.identity;
  EXPECT_EQ(id.truth, 400);
  EXPECT_EQ(id.hypotheses, 420);
  EXPECT_EQ(id.idtp, 300);
  EXPECT_NEAR(id.idf1, 600.0 / 820.0, 1e-12);
  EXPECT_NEAR(id.idp, 300.0 / 420.0, 1e-12);
  EXPECT_NEAR(id.idr, 0.75, 1e-12);
  EXPECT_EQ(e.duplicates.duplicate_target_frames, 0);
  EXPECT_NEAR(e.tracks_per_target, 1.5, 1e-12);  // a: 1 and 3, b: 2
}

// Targets that are not scored are don't-care: a track on a ship beyond max_range_m, or on
// one hidden behind another, is no false positive, and a hidden stretch breaks no identity.
TEST(EvaluateTracks, TracksOnUnscoredTargetsAreDontCare) {
  Mover hidden{"hidden", 500, 2000, 0, 8};
  hidden.visible_to_s = 5.0;
  auto truth = Truth({{"near", -300, 1500, 90, 12}, {"far", 0, 3500, 0, 12}, hidden}, 20, 10);
  for (size_t f = 100; f < truth.size(); ++f) {
    truth[f].targets[2].left.state = TruthViewState::kVisible;  // hidden 5 s .. 10 s
  }
  std::vector<TrackRow> rows;
  for (size_t t = 0; t < 3; ++t) AddTrack(truth, t, 1 + static_cast<int>(t), 0, 200, &rows);
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_EQ(e.clear_mot.truth, 200 + 150);
  EXPECT_EQ(e.clear_mot.false_positives, 0);
  EXPECT_EQ(e.clear_mot.switches, 0);
  EXPECT_DOUBLE_EQ(e.clear_mot.mota, 1.0);
  EXPECT_EQ(e.identity.hypotheses, 350);
  EXPECT_DOUBLE_EQ(e.identity.idf1, 1.0);
  // Through the occlusion the hidden ship's track is kept, but with a new number after it
  // is a switch for CLEAR-MOT (the truth's last correspondence was another hypothesis).
  rows.clear();
  AddTrack(truth, 0, 1, 0, 200, &rows);
  AddTrack(truth, 2, 3, 0, 50, &rows);
  AddTrack(truth, 2, 7, 100, 200, &rows);
  const TrackEvaluation renumbered = EvaluateTracks(truth, rows, {});
  EXPECT_EQ(renumbered.clear_mot.switches, 1);
  ASSERT_EQ(renumbered.targets[2].mot_switches.size(), 1u);
  EXPECT_NEAR(renumbered.targets[2].mot_switches[0].time_s, 10.0, 1e-9);
  EXPECT_EQ(renumbered.targets[2].mot_switches[0].from_id, 3);
  EXPECT_EQ(renumbered.targets[2].mot_switches[0].to_id, 7);
  EXPECT_EQ(renumbered.id_switches, 0);  // the older count forgets across a hidden stretch
  // IDTP 200 + 100 (hidden with 7) of 350 each way.
  EXPECT_NEAR(renumbered.identity.idf1, 300.0 / 350.0, 1e-12);
}

// Course +5° off until 6 s, +1° until 12 s, +5° again for half a second, then +2°, and +4°
// from 30 s on; speed +0.2 kn, -0.3 kn from 30 s. With 3°, 0.5 kn held for 10 s the vector
// is valid from 12.5 s (the run from 6 s breaks at 12 s). Once valid (12.5 .. 39.9 s, 275
// rows): course |errors| 175 x 2° and 100 x 4°: median (index 137) 2°, p95 (index 260.3) 4°;
// speed 175 x 0.2 and 100 x 0.3 kn: median 0.2, p95 0.3.
TEST(EvaluateTracks, TimeToValidVectorAndErrorsOnceValid) {
  const auto truth = Truth({{"crosser", -1200, 2000, 100, 15}}, 40, 12);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 2, 20, 400, &rows, [](TrackRow* r) {
    const double t = r->time_s;
    r->course_deg += t < 6.0 ? 5.0 : t < 12.0 ? 1.0 : t < 12.5 ? 5.0 : t < 30.0 ? 2.0 : 4.0;
    r->speed_kn += t < 30.0 ? 0.2 : -0.3;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  const TargetEvaluation& t = e.targets[0];
  EXPECT_NEAR(t.first_valid_vector_s, 12.5, 1e-9);
  EXPECT_NEAR(t.time_to_valid_vector_s, 12.5, 1e-9);
  EXPECT_EQ(t.vector_errors.course_deg.count, 275);
  EXPECT_NEAR(t.vector_errors.course_deg.median, 2.0, 1e-9);
  EXPECT_NEAR(t.vector_errors.course_deg.p95, 4.0, 1e-9);
  EXPECT_NEAR(t.vector_errors.speed_kn.median, 0.2, 1e-9);
  EXPECT_NEAR(t.vector_errors.speed_kn.p95, 0.3, 1e-9);
  EXPECT_EQ(e.targets_with_valid_vector, 1);
  EXPECT_EQ(e.targets_without_valid_vector, 0);
  EXPECT_NEAR(e.time_to_valid_vector_median_s, 12.5, 1e-9);
  EXPECT_NEAR(e.vector_errors.course_deg.p95, 4.0, 1e-9);
  EXPECT_THAT(e.valid_vector_rule, HasSubstr("against the truth"));

  // Held for 9.9 s only, then off: never valid. A tighter hold finds the 6 s start.
  rows.clear();
  AddTrack(truth, 0, 2, 0, 400, &rows,
           [](TrackRow* r) { r->course_deg += r->time_s < 5.0 || r->time_s >= 14.9 ? 6.0 : 0.0; });
  const TrackEvaluation never = EvaluateTracks(truth, rows, {});
  EXPECT_TRUE(std::isnan(never.targets[0].first_valid_vector_s));
  EXPECT_TRUE(std::isnan(never.targets[0].time_to_valid_vector_s));
  EXPECT_EQ(never.vector_errors.course_deg.count, 0);
  EXPECT_EQ(never.targets_without_valid_vector, 1);
  EXPECT_TRUE(std::isnan(never.time_to_valid_vector_max_s));
  TrackEvaluationOptions shorter;
  shorter.valid_hold_s = 5.0;
  EXPECT_NEAR(EvaluateTracks(truth, rows, shorter).targets[0].first_valid_vector_s, 5.0, 1e-9);
}

// With the tracker's own verdict in the file, a vector is valid when the tracker says so, and
// the errors are those of the vectors it shows as valid: here from 20 s, with a second at 30 s
// it took back (9 deg off) left out.
TEST(EvaluateTracks, TheTrackersVerdictDecidesWhenItHasOne) {
  const auto truth = Truth({{"crosser", -1200, 2000, 100, 15}}, 40, 12);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 2, 20, 400, &rows, [](TrackRow* r) {
    const double t = r->time_s;
    const bool taken_back = t >= 30.0 && t < 31.0;
    r->vector_valid = t >= 20.0 && !taken_back;
    r->course_deg += t < 20.0 ? 5.0 : taken_back ? 9.0 : 1.0;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  const TargetEvaluation& t = e.targets[0];
  EXPECT_NEAR(t.first_valid_vector_s, 20.0, 1e-9);
  EXPECT_NEAR(t.vector_errors.course_deg.median, 1.0, 1e-9);
  EXPECT_NEAR(t.vector_errors.course_deg.p95, 1.0, 1e-9);
  EXPECT_THAT(e.valid_vector_rule, HasSubstr("own verdict"));
  // Never called valid: none, though the vector agrees with the truth all along.
  for (TrackRow& r : rows) {
    r.vector_valid = false;
    r.course_deg = truth[static_cast<size_t>(r.frame)].targets[0].course_deg;
  }
  EXPECT_TRUE(std::isnan(EvaluateTracks(truth, rows, {}).targets[0].first_valid_vector_s));
}

TEST(EvaluateTracks, SlowTargetsVectorIsItsSpeedOnly) {
  // A buoy (0.5 kn drift, below min_course_speed_kn): any course, speed within 0.5 kn.
  const auto truth = Truth({{"buoy", 200, 800, 45, 0.5}}, 15, 10);
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 1, 0, 150, &rows, [](TrackRow* r) {
    r->course_deg = 200.0;
    r->speed_kn = 0.9;
  });
  const TrackEvaluation e = EvaluateTracks(truth, rows, {});
  EXPECT_NEAR(e.targets[0].first_valid_vector_s, 0.0, 1e-9);
  EXPECT_EQ(e.targets[0].vector_errors.course_deg.count, 0);
  EXPECT_NEAR(e.targets[0].vector_errors.speed_kn.median, 0.4, 1e-9);
}

TEST(AbsoluteErrorQuantiles, InterpolatesBetweenOrderStatistics) {
  // |errors| sorted 1, 2, 3, 4: the median at 1.5 is 2.5, the 95th percentile at 2.85 is 3.85.
  const ErrorQuantiles q = AbsoluteErrorQuantiles({-4.0, 1.0, std::nan(""), 2.0, -3.0});
  EXPECT_EQ(q.count, 4);
  EXPECT_NEAR(q.median, 2.5, 1e-12);
  EXPECT_NEAR(q.p95, 3.85, 1e-12);
  const ErrorQuantiles one = AbsoluteErrorQuantiles({-7.0});
  EXPECT_DOUBLE_EQ(one.median, 7.0);
  EXPECT_DOUBLE_EQ(one.p95, 7.0);
  EXPECT_TRUE(std::isnan(AbsoluteErrorQuantiles({}).median));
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
  options = {};
  options.valid_speed_kn = -1.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
