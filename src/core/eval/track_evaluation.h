#pragma once

#include "core/eval/mot_metrics.h"
#include "core/eval/track_association.h"
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"

#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// How `lookout evaluate` scores a tracks file against the simulator's ground truth (issue 4's
// goals: time to track, position, range, course, speed and CPA errors, false tracks, ID
// switches, missed targets; issue 20's: duplicates, fragmentation, CLEAR-MOT and identity
// scores, time to a valid vector and the vector error once valid).
struct TrackEvaluationOptions {
  AssociationGate gate;
  // A truth target is scored while its left view is visible or partly hull-down and it lies
  // within this range.
  double max_range_m = 3000.0;  // 100..100000
  // Course, speed and CPA are scored from this long after a target's first track on (the
  // filters have settled); shorter recordings report them as unknown.
  double settle_s = 60.0;  // 0..3600
  // A target visible at least this long that is never tracked is missed.
  double min_visible_s = 3.0;  // 0..3600
  // A track in state tracking for at least this many frames that matches no target is false.
  int false_track_min_frames = 3;  // 1..100000
  // Course of slower targets is not scored: a drifting buoy has none.
  double min_course_speed_kn = 1.0;  // 0..100
  // A track's vector is valid from its first row the tracker calls valid (the tracks file's
  // vector column). Files written before that column are judged against the truth: from the
  // first row from which its course stays within valid_course_deg and its speed within
  // valid_speed_kn of the truth for valid_hold_s.
  double valid_course_deg = 3.0;  // 0..180
  double valid_speed_kn = 0.5;    // 0..100
  double valid_hold_s = 10.0;     // 0..3600
  void Check() const;
};

// RMS errors of a target's track over a set of frames; NaN where no frame had the value.
struct TrackErrors {
  int frames = 0;                // frames with a track on the target
  double position_rmse_m = 0.0;  // in the world's (x, z)
  double range_error_rms_percent = 0.0;
  double course_error_rms_deg = 0.0;  // over ground
  double speed_error_rms_kn = 0.0;    // over ground
  double cpa_error_rms_m = 0.0;       // against the CPA of the true relative motion
};

// Median and 95th percentile of absolute errors: linear interpolation between order
// statistics (the p-quantile of n sorted values sits at (n - 1) p); NaN without values.
struct ErrorQuantiles {
  int count = 0;
  double median = 0.0;
  double p95 = 0.0;
};

// Course and speed errors of valid vectors.
struct VectorErrors {
  ErrorQuantiles course_deg;  // |course error|, targets at min_course_speed_kn or faster
  ErrorQuantiles speed_kn;    // |speed error|
};

struct TargetEvaluation {
  std::string name;
  std::string type;
  double visible_s = 0.0;        // scored time: visible and within max_range_m
  double tracked_s = 0.0;        // of that, with a track on it in state tracking
  double first_visible_s = 0.0;  // NaN when never visible
  double first_track_s = 0.0;    // first frame a track on it was in state tracking; NaN: never
  double time_to_track_s = 0.0;  // first_track_s - first_visible_s, at least 0; NaN: never
  TrackErrors all;               // every scored frame with a track in state tracking
  TrackErrors settled;           // those at least settle_s after the first track
  std::vector<int> ids;          // target numbers that followed it
  int id_switches = 0;           // the following number changed while it stayed visible
  bool missed = false;           // visible for min_visible_s or longer, never tracked

  // A row *lies on* this target when it is in state tracking (a confirmed track), within its
  // gate, and nearer to it than to any other target, in units of each one's gate radius. This
  // relation is many to one (unlike the per-frame matching above), so it sees duplicates.
  int scored_frames = 0;             // frames in which it was scored
  int duplicate_frames = 0;          // of those, with two or more rows lying on it
  double duplicate_share = 0.0;      // duplicate_frames / scored_frames; NaN when never scored
  double longest_duplicate_s = 0.0;  // longest run of consecutive duplicate frames
  // Fragmentation: the tracks (number lives) that lay on it in false_track_min_frames scored
  // frames or more, by target number.
  std::vector<int> tracks_on;
  // The first time one of those tracks had a valid vector (see TrackEvaluationOptions); NaN:
  // never. time_to_valid_vector_s counts from first_visible_s, at least 0.
  double first_valid_vector_s = 0.0;
  double time_to_valid_vector_s = 0.0;
  // Errors of the rows lying on it in scored frames from their track's valid time on.
  VectorErrors vector_errors;
  // CLEAR-MOT mismatches on it (TrackEvaluation::clear_mot): a new track took it over.
  struct Switch {
    double time_s = 0.0;
    int from_id = 0;  // target number of the track it last had
    int to_id = 0;    // and of the one that took it over
  };
  std::vector<Switch> mot_switches;
};

// Duplicates over all targets.
struct DuplicateSummary {
  int scored_target_frames = 0;     // Σ scored_frames
  int duplicate_target_frames = 0;  // Σ duplicate_frames
  double share = 0.0;               // of the two; NaN without scored frames
  int frames_with_targets = 0;      // frames with a target scored
  int frames_with_duplicates = 0;   // of those, frames with a target duplicated
  double frame_share = 0.0;         // of the two; NaN without such frames
  double longest_s = 0.0;           // longest duplicate run of any target
  std::string longest_target;       // its name; empty without duplicates
};

struct TrackEvaluation {
  std::vector<TargetEvaluation> targets;  // in the truth's order
  double duration_s = 0.0;
  int tracks = 0;  // tracks in the file (a reused number counts again)
  std::vector<int> false_track_ids;
  double false_tracks_per_min = 0.0;
  int id_switches = 0;
  int missed_targets = 0;

  DuplicateSummary duplicates;
  // Fragmentation: mean size of tracks_on over the targets with a track on them; NaN: none.
  double tracks_per_target = 0.0;
  int targets_with_tracks = 0;
  // CLEAR-MOT and identity scores. Truth: each frame's scored targets. Hypotheses: the rows
  // in state tracking, one identity per track (number life), less those lying on a target
  // that is not scored (hidden, hull-down, beyond max_range_m: don't-care, as the benchmarks
  // leave out hypotheses on ignored objects). Threshold: the target's gate radius.
  ClearMot clear_mot;
  IdentityScores identity;
  // How a vector was judged valid (the rule of TrackEvaluationOptions, in words).
  std::string valid_vector_rule;
  int targets_with_valid_vector = 0;           // of the targets with a track on them
  int targets_without_valid_vector = 0;        // tracked (tracks_on not empty), never valid
  double time_to_valid_vector_max_s = 0.0;     // over the targets with one; NaN: none
  double time_to_valid_vector_median_s = 0.0;  // ditto
  VectorErrors vector_errors;                  // pooled over every target
};

// Scores `rows` (a tracks file) against `truth` (the recording's truth.jsonl).
TrackEvaluation EvaluateTracks(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const TrackEvaluationOptions& options);

// Quantiles of |errors| (non-finite values left out).
ErrorQuantiles AbsoluteErrorQuantiles(std::vector<double> errors);

// The closest point of approach of a truth target at that instant, from its true motion
// relative to own ship (ground velocity minus `own_speed_kn` along +Z), on the whole line of
// relative motion (also when it has passed); its range when it keeps station with us.
double TruthCpaM(const TruthTarget& target, double own_speed_kn);
// The same with own ship's velocity over ground in the world frame (TruthFrame::OwnVelocityMps:
// along its course over ground, which differs from the heading when it yaws).
double TruthCpaM(const TruthTarget& target, const Eigen::Vector2d& own_velocity_mps);

}  // namespace lookout
