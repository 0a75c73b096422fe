#pragma once

#include "core/eval/track_association.h"
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"

#include <string>
#include <vector>

namespace lookout {

// How `lookout evaluate` scores a tracks file against the simulator's ground truth (issue 4's
// goals: time to track, position, range, course, speed and CPA errors, false tracks, ID
// switches, missed targets).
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
};

struct TrackEvaluation {
  std::vector<TargetEvaluation> targets;  // in the truth's order
  double duration_s = 0.0;
  int tracks = 0;  // tracks in the file (a reused number counts again)
  std::vector<int> false_track_ids;
  double false_tracks_per_min = 0.0;
  int id_switches = 0;
  int missed_targets = 0;
};

// Scores `rows` (a tracks file) against `truth` (the recording's truth.jsonl).
TrackEvaluation EvaluateTracks(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const TrackEvaluationOptions& options);

// The closest point of approach of a truth target at that instant, from its true motion
// relative to own ship (ground velocity minus own velocity along +Z), on the whole line of
// relative motion (also when it has passed); its range when it keeps station with us.
double TruthCpaM(const TruthTarget& target, double own_speed_kn);

}  // namespace lookout
