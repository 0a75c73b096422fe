#include "core/eval/track_evaluation.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include <Eigen/Core>

namespace lookout {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Wrapped into [-180, 180): 359° against 1° is 2° off.
double CourseErrorDeg(double course_deg, double truth_deg) {
  const double d = std::fmod(course_deg - truth_deg, 360.0);
  return d - 360.0 * std::floor((d + 180.0) / 360.0);
}

// Root mean square of the finite values added.
class Rms {
 public:
  void Add(double error) {
    if (!std::isfinite(error)) return;
    sum_squares_ += error * error;
    ++count_;
  }
  double Value() const { return count_ > 0 ? std::sqrt(sum_squares_ / count_) : kNan; }

 private:
  double sum_squares_ = 0.0;
  int count_ = 0;
};

// The RMS of each error over one set of frames.
struct ErrorSums {
  int frames = 0;
  Rms position, range_percent, course, speed, cpa;

  void Add(const TrackRow& row, const TruthTarget& truth, const Eigen::Vector2d& own_velocity_mps,
           const TrackEvaluationOptions& options) {
    ++frames;
    position.Add(std::hypot(row.x_m - truth.position_m.x(), row.z_m - truth.position_m.z()));
    range_percent.Add(100.0 * (row.range_m - truth.range_m) / truth.range_m);
    if (truth.speed_kn >= options.min_course_speed_kn) {
      course.Add(CourseErrorDeg(row.course_deg, truth.course_deg));
    }
    speed.Add(row.speed_kn - truth.speed_kn);
    cpa.Add(row.cpa_m - TruthCpaM(truth, own_velocity_mps));
  }

  TrackErrors Result() const {
    return {frames,         position.Value(), range_percent.Value(),
            course.Value(), speed.Value(),    cpa.Value()};
  }
};

bool IsScored(const TruthTarget& target, const TrackEvaluationOptions& options) {
  const bool seen = target.left.state == TruthViewState::kVisible ||
                    target.left.state == TruthViewState::kPartlyHullDown;
  return seen && target.range_m <= options.max_range_m;
}

// Nominal time between truth frames.
double FrameIntervalS(const std::vector<TruthFrame>& truth) {
  if (truth.size() < 2) return 0.0;
  return (truth.back().time_s - truth.front().time_s) / static_cast<double>(truth.size() - 1);
}

void CheckSameTargets(const std::vector<TruthFrame>& truth) {
  for (const TruthFrame& frame : truth) {
    LOOKOUT_CHECK(frame.targets.size() == truth.front().targets.size())
        << "truth: frame " << frame.frame << " has " << frame.targets.size() << " targets, frame "
        << truth.front().frame << " has " << truth.front().targets.size()
        << " (the simulator writes every target in every frame)";
  }
}

// Per frame, the row that follows truth target `t` (-1: none): among the tracks assigned to
// it, in state tracking, the one that followed it last keeps it while it is there, else the
// nearest takes over.
std::vector<int> FollowingRows(size_t t, const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows, const TrackAssociation& assoc,
                               const std::vector<std::vector<size_t>>& rows_of_frame) {
  std::vector<int> followers(truth.size(), -1);
  int last_track = -1;
  for (size_t f = 0; f < truth.size(); ++f) {
    const TruthTarget& target = truth[f].targets[t];
    double best_m = std::numeric_limits<double>::infinity();
    for (size_t r : rows_of_frame[f]) {
      const int track = assoc.row_track[r];
      if (assoc.tracks[track].truth_target != static_cast<int>(t) || rows[r].state != "tracking") {
        continue;
      }
      const double d =
          std::hypot(rows[r].x_m - target.position_m.x(), rows[r].z_m - target.position_m.z());
      const bool incumbent = track == last_track;
      if (incumbent || d < best_m) {
        followers[f] = static_cast<int>(r);
        best_m = incumbent ? -1.0 : d;  // nothing displaces the incumbent
      }
    }
    if (followers[f] >= 0) last_track = assoc.row_track[followers[f]];
  }
  return followers;
}

// Scores truth target `t` from the rows that followed it.
TargetEvaluation EvaluateTarget(size_t t, const std::vector<TruthFrame>& truth,
                                const std::vector<TrackRow>& rows, const TrackAssociation& assoc,
                                const std::vector<int>& followers,
                                const TrackEvaluationOptions& options) {
  TargetEvaluation out;
  out.name = truth.front().targets[t].name;
  out.type = truth.front().targets[t].type;
  out.first_visible_s = out.first_track_s = out.time_to_track_s = kNan;
  std::set<int> ids;
  for (size_t f = 0; f < truth.size(); ++f) {
    if (followers[f] < 0) continue;
    ids.insert(rows[followers[f]].id);
    // Acquired: the first frame a track on it is in state tracking and in its gate.
    if (std::isnan(out.first_track_s) && assoc.row_truth[followers[f]] == static_cast<int>(t)) {
      out.first_track_s = truth[f].time_s;
    }
  }
  out.ids.assign(ids.begin(), ids.end());

  const double interval_s = FrameIntervalS(truth);
  ErrorSums all, settled;
  int last_id = -1;  // following number while it stays visible
  for (size_t f = 0; f < truth.size(); ++f) {
    const TruthTarget& target = truth[f].targets[t];
    if (!IsScored(target, options)) {
      last_id = -1;
      continue;
    }
    out.visible_s += interval_s;
    if (std::isnan(out.first_visible_s)) out.first_visible_s = truth[f].time_s;
    if (followers[f] < 0) continue;
    out.tracked_s += interval_s;
    const TrackRow& row = rows[followers[f]];
    if (last_id >= 0 && row.id != last_id) ++out.id_switches;
    last_id = row.id;
    all.Add(row, target, truth[f].OwnVelocityMps(), options);
    if (truth[f].time_s >= out.first_track_s + options.settle_s) {
      settled.Add(row, target, truth[f].OwnVelocityMps(), options);
    }
  }
  out.all = all.Result();
  out.settled = settled.Result();
  if (!std::isnan(out.first_track_s) && !std::isnan(out.first_visible_s)) {
    out.time_to_track_s = std::max(0.0, out.first_track_s - out.first_visible_s);
  }
  out.missed = std::isnan(out.first_track_s) && out.visible_s >= options.min_visible_s;
  return out;
}

// Per row, the target it lies on (-1: none): rows in state tracking only, the nearest target
// in units of each target's gate radius among those whose gate holds the row.
std::vector<int> RowsOnTargets(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const std::vector<size_t>& row_frame, const AssociationGate& gate) {
  std::vector<int> on(rows.size(), -1);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].state != "tracking") continue;
    const TruthFrame& frame = truth[row_frame[r]];
    double best = std::numeric_limits<double>::infinity();
    for (size_t t = 0; t < frame.targets.size(); ++t) {
      const TruthTarget& target = frame.targets[t];
      const double d =
          std::hypot(rows[r].x_m - target.position_m.x(), rows[r].z_m - target.position_m.z());
      const double radius_m = gate.RadiusM(target);
      if (d <= radius_m && d / radius_m < best) {
        best = d / radius_m;
        on[r] = static_cast<int>(t);
      }
    }
  }
  return on;
}

// Duplicate frames and their longest run for target `t`; `on_count[f][t]` rows lie on it.
void ScoreDuplicates(size_t t, const std::vector<TruthFrame>& truth,
                     const std::vector<std::vector<int>>& on_count,
                     const TrackEvaluationOptions& options, double interval_s,
                     TargetEvaluation* out) {
  int run = 0, longest = 0;
  for (size_t f = 0; f < truth.size(); ++f) {
    if (!IsScored(truth[f].targets[t], options)) {
      run = 0;
      continue;
    }
    ++out->scored_frames;
    if (on_count[f][t] >= 2) {
      ++out->duplicate_frames;
      longest = std::max(longest, ++run);
    } else {
      run = 0;
    }
  }
  out->duplicate_share = out->scored_frames > 0
                             ? static_cast<double>(out->duplicate_frames) / out->scored_frames
                             : kNan;
  out->longest_duplicate_s = longest * interval_s;
}

// Whether a row's vector agrees with the truth within the validity tolerances.
bool VectorAgrees(const TrackRow& row, const TruthTarget& target,
                  const TrackEvaluationOptions& options) {
  if (!(std::abs(row.speed_kn - target.speed_kn) <= options.valid_speed_kn)) return false;
  if (target.speed_kn < options.min_course_speed_kn) return true;
  return std::abs(CourseErrorDeg(row.course_deg, target.course_deg)) <= options.valid_course_deg;
}

// Whether every row carries the tracker's own verdict on its vector (the vector column).
bool RowsFlagValidity(const std::vector<TrackRow>& rows) {
  return !rows.empty() && std::all_of(rows.begin(), rows.end(),
                                      [](const TrackRow& r) { return r.vector_valid.has_value(); });
}

// The index into track.rows from which the track's vector is valid on target `t`; -1: never.
// With the tracker's verdict (`flagged`): its first row on t that it calls valid. Without
// (older files): its first row on t that agrees with the truth, and so do all its rows for
// valid_hold_s after (half a frame's slack).
int ValidFrom(const Track& track, size_t t, const std::vector<TruthFrame>& truth,
              const std::vector<TrackRow>& rows, const std::vector<size_t>& row_frame,
              const std::vector<int>& on, const TrackEvaluationOptions& options, double interval_s,
              bool flagged) {
  const int n = static_cast<int>(track.rows.size());
  if (flagged) {
    for (int i = 0; i < n; ++i) {
      const size_t r = track.rows[i];
      if (on[r] == static_cast<int>(t) && *rows[r].vector_valid) return i;
    }
    return -1;
  }
  // The time up to which the rows agree without a break, from each row on.
  std::vector<double> agrees_until_s(n, kNan);
  for (int i = n - 1; i >= 0; --i) {
    const size_t r = track.rows[i];
    const TruthFrame& frame = truth[row_frame[r]];
    if (on[r] != static_cast<int>(t) || !VectorAgrees(rows[r], frame.targets[t], options)) {
      continue;
    }
    agrees_until_s[i] =
        i + 1 < n && !std::isnan(agrees_until_s[i + 1]) ? agrees_until_s[i + 1] : frame.time_s;
  }
  for (int i = 0; i < n; ++i) {
    const double from_s = truth[row_frame[track.rows[i]]].time_s;
    if (agrees_until_s[i] - from_s >= options.valid_hold_s - 0.5 * interval_s) return i;
  }
  return -1;
}

// The p-quantile of sorted values, interpolated between order statistics.
double SortedQuantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNan;
  const double at = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(at));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - below) * (sorted[above] - sorted[below]);
}

// The errors collected for one target (or all).
struct VectorErrorSamples {
  std::vector<double> course_deg, speed_kn;
  VectorErrors Result() const {
    return {AbsoluteErrorQuantiles(course_deg), AbsoluteErrorQuantiles(speed_kn)};
  }
};

// Fragmentation, valid vectors and their errors for every target; `flagged`: the rows carry
// the tracker's verdict (RowsFlagValidity).
void ScoreVectors(const std::vector<TruthFrame>& truth, const std::vector<TrackRow>& rows,
                  const TrackAssociation& assoc, const std::vector<int>& on,
                  const TrackEvaluationOptions& options, double interval_s, bool flagged,
                  TrackEvaluation* out) {
  const size_t n_targets = out->targets.size();
  std::vector<VectorErrorSamples> samples(n_targets);
  VectorErrorSamples pooled;
  for (TargetEvaluation& t : out->targets) t.first_valid_vector_s = kNan;
  for (const Track& track : assoc.tracks) {
    std::map<int, int> scored_rows_on;  // target -> rows of this track on it, scored frames
    for (size_t r : track.rows) {
      if (on[r] >= 0 && IsScored(truth[assoc.row_frame[r]].targets[on[r]], options)) {
        ++scored_rows_on[on[r]];
      }
    }
    for (const auto& [t, count] : scored_rows_on) {
      if (count < options.false_track_min_frames) continue;
      TargetEvaluation& target = out->targets[t];
      target.tracks_on.push_back(track.id);
      const int from =
          ValidFrom(track, t, truth, rows, assoc.row_frame, on, options, interval_s, flagged);
      if (from < 0) continue;
      const double valid_s = truth[assoc.row_frame[track.rows[from]]].time_s;
      if (std::isnan(target.first_valid_vector_s) || valid_s < target.first_valid_vector_s) {
        target.first_valid_vector_s = valid_s;
      }
      for (size_t i = from; i < track.rows.size(); ++i) {
        const size_t r = track.rows[i];
        const TruthTarget& truth_target = truth[assoc.row_frame[r]].targets[t];
        // With the verdict, the errors of the vectors the officer is shown as valid.
        if (on[r] != t || !IsScored(truth_target, options)) continue;
        if (flagged && !*rows[r].vector_valid) continue;
        if (truth_target.speed_kn >= options.min_course_speed_kn) {
          const double e = CourseErrorDeg(rows[r].course_deg, truth_target.course_deg);
          samples[t].course_deg.push_back(e);
          pooled.course_deg.push_back(e);
        }
        samples[t].speed_kn.push_back(rows[r].speed_kn - truth_target.speed_kn);
        pooled.speed_kn.push_back(rows[r].speed_kn - truth_target.speed_kn);
      }
    }
  }
  std::vector<double> times_to_valid_s;
  int tracked = 0;
  size_t tracks_on = 0;
  for (size_t t = 0; t < n_targets; ++t) {
    TargetEvaluation& target = out->targets[t];
    target.vector_errors = samples[t].Result();
    target.time_to_valid_vector_s =
        std::isnan(target.first_valid_vector_s) || std::isnan(target.first_visible_s)
            ? kNan
            : std::max(0.0, target.first_valid_vector_s - target.first_visible_s);
    if (target.tracks_on.empty()) continue;
    ++tracked;
    tracks_on += target.tracks_on.size();
    if (std::isnan(target.first_valid_vector_s)) {
      ++out->targets_without_valid_vector;
    } else {
      ++out->targets_with_valid_vector;
      if (!std::isnan(target.time_to_valid_vector_s)) {
        times_to_valid_s.push_back(target.time_to_valid_vector_s);
      }
    }
  }
  out->targets_with_tracks = tracked;
  out->tracks_per_target = tracked > 0 ? static_cast<double>(tracks_on) / tracked : kNan;
  std::sort(times_to_valid_s.begin(), times_to_valid_s.end());
  out->time_to_valid_vector_max_s = times_to_valid_s.empty() ? kNan : times_to_valid_s.back();
  out->time_to_valid_vector_median_s = SortedQuantile(times_to_valid_s, 0.5);
  out->vector_errors = pooled.Result();
}

// The frames as the multi-object tracking benchmarks see them (TrackEvaluation::clear_mot).
std::vector<MotFrame> MotFrames(const std::vector<TruthFrame>& truth,
                                const std::vector<TrackRow>& rows, const TrackAssociation& assoc,
                                const std::vector<int>& on,
                                const std::vector<std::vector<size_t>>& rows_of_frame,
                                const TrackEvaluationOptions& options) {
  std::vector<MotFrame> frames(truth.size());
  for (size_t f = 0; f < truth.size(); ++f) {
    MotFrame& mot = frames[f];
    const std::vector<TruthTarget>& targets = truth[f].targets;
    for (size_t t = 0; t < targets.size(); ++t) {
      if (IsScored(targets[t], options)) mot.truth_ids.push_back(static_cast<int>(t));
    }
    std::vector<size_t> hypotheses;
    for (size_t r : rows_of_frame[f]) {
      if (rows[r].state != "tracking") continue;
      if (on[r] >= 0 && !IsScored(targets[on[r]], options)) continue;  // don't-care
      hypotheses.push_back(r);
      mot.hypothesis_ids.push_back(assoc.row_track[r]);
    }
    mot.distance_m.resize(mot.truth_ids.size(), hypotheses.size());
    for (size_t i = 0; i < mot.truth_ids.size(); ++i) {
      const TruthTarget& target = targets[mot.truth_ids[i]];
      for (size_t j = 0; j < hypotheses.size(); ++j) {
        const TrackRow& row = rows[hypotheses[j]];
        const double d =
            std::hypot(row.x_m - target.position_m.x(), row.z_m - target.position_m.z());
        mot.distance_m(i, j) =
            d <= options.gate.RadiusM(target) ? d : std::numeric_limits<double>::infinity();
      }
    }
  }
  return frames;
}

std::string ValidVectorRule(const TrackEvaluationOptions& options, bool flagged) {
  if (flagged) {
    return "by the tracker's own verdict (the tracks file's vector column), errors over the "
           "vectors it shows as valid";
  }
  char text[256];
  std::snprintf(text, sizeof(text),
                "against the truth (the tracks file has no validity flag): course within %g deg "
                "(targets at %g kn or more) and speed within %g kn, held for %g s",
                options.valid_course_deg, options.min_course_speed_kn, options.valid_speed_kn,
                options.valid_hold_s);
  return text;
}

}  // namespace

void TrackEvaluationOptions::Check() const {
  gate.Check();
  LOOKOUT_CHECK(max_range_m >= 100.0 && max_range_m <= 100000.0)
      << "max_range_m must be in [100, 100000], got " << max_range_m;
  LOOKOUT_CHECK(settle_s >= 0.0 && settle_s <= 3600.0)
      << "settle_s must be in [0, 3600], got " << settle_s;
  LOOKOUT_CHECK(min_visible_s >= 0.0 && min_visible_s <= 3600.0)
      << "min_visible_s must be in [0, 3600], got " << min_visible_s;
  LOOKOUT_CHECK(false_track_min_frames >= 1 && false_track_min_frames <= 100000)
      << "false_track_min_frames must be in [1, 100000], got " << false_track_min_frames;
  LOOKOUT_CHECK(min_course_speed_kn >= 0.0 && min_course_speed_kn <= 100.0)
      << "min_course_speed_kn must be in [0, 100], got " << min_course_speed_kn;
  LOOKOUT_CHECK(valid_course_deg >= 0.0 && valid_course_deg <= 180.0)
      << "valid_course_deg must be in [0, 180], got " << valid_course_deg;
  LOOKOUT_CHECK(valid_speed_kn >= 0.0 && valid_speed_kn <= 100.0)
      << "valid_speed_kn must be in [0, 100], got " << valid_speed_kn;
  LOOKOUT_CHECK(valid_hold_s >= 0.0 && valid_hold_s <= 3600.0)
      << "valid_hold_s must be in [0, 3600], got " << valid_hold_s;
}

ErrorQuantiles AbsoluteErrorQuantiles(std::vector<double> errors) {
  std::vector<double> sorted;
  for (double e : errors) {
    if (std::isfinite(e)) sorted.push_back(std::abs(e));
  }
  std::sort(sorted.begin(), sorted.end());
  return {static_cast<int>(sorted.size()), SortedQuantile(sorted, 0.5),
          SortedQuantile(sorted, 0.95)};
}

double TruthCpaM(const TruthTarget& target, double own_speed_kn) {
  return TruthCpaM(target, Eigen::Vector2d(0.0, own_speed_kn * kKnotMps));
}

double TruthCpaM(const TruthTarget& target, const Eigen::Vector2d& own_velocity_mps) {
  // Computed here from the truth, not with the tracker's ComputeEncounter: the referee must
  // not share the code it judges.
  const double course_rad = DegToRad(target.course_deg);
  const Eigen::Vector2d velocity_rel_mps =
      kKnotMps * target.speed_kn * Eigen::Vector2d(std::sin(course_rad), std::cos(course_rad)) -
      own_velocity_mps;
  const Eigen::Vector2d xz(target.position_m.x(), target.position_m.z());
  const double v2 = velocity_rel_mps.squaredNorm();
  if (v2 < 1e-12) return xz.norm();
  return (xz - xz.dot(velocity_rel_mps) / v2 * velocity_rel_mps).norm();
}

TrackEvaluation EvaluateTracks(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const TrackEvaluationOptions& options) {
  options.Check();
  LOOKOUT_CHECK(!truth.empty()) << "truth: no frames to evaluate against";
  CheckSameTargets(truth);
  const TrackAssociation assoc = AssociateTracks(truth, rows, options.gate);
  std::vector<std::vector<size_t>> rows_of_frame(truth.size());
  for (size_t r = 0; r < rows.size(); ++r) rows_of_frame[assoc.row_frame[r]].push_back(r);

  const std::vector<int> on = RowsOnTargets(truth, rows, assoc.row_frame, options.gate);
  const size_t n_targets = truth.front().targets.size();
  std::vector<std::vector<int>> on_count(truth.size(), std::vector<int>(n_targets, 0));
  for (size_t r = 0; r < rows.size(); ++r) {
    if (on[r] >= 0) ++on_count[assoc.row_frame[r]][on[r]];
  }
  const double interval_s = FrameIntervalS(truth);

  TrackEvaluation out;
  out.duration_s = interval_s * static_cast<double>(truth.size());
  out.tracks = static_cast<int>(assoc.tracks.size());
  for (size_t t = 0; t < n_targets; ++t) {
    const std::vector<int> followers = FollowingRows(t, truth, rows, assoc, rows_of_frame);
    out.targets.push_back(EvaluateTarget(t, truth, rows, assoc, followers, options));
    TargetEvaluation& target = out.targets.back();
    out.id_switches += target.id_switches;
    out.missed_targets += target.missed ? 1 : 0;
    ScoreDuplicates(t, truth, on_count, options, interval_s, &target);
  }

  DuplicateSummary& dup = out.duplicates;
  for (const TargetEvaluation& t : out.targets) {
    dup.scored_target_frames += t.scored_frames;
    dup.duplicate_target_frames += t.duplicate_frames;
    if (t.longest_duplicate_s > dup.longest_s) {
      dup.longest_s = t.longest_duplicate_s;
      dup.longest_target = t.name;
    }
  }
  dup.share = dup.scored_target_frames > 0
                  ? static_cast<double>(dup.duplicate_target_frames) / dup.scored_target_frames
                  : kNan;
  for (size_t f = 0; f < truth.size(); ++f) {
    bool scored = false, duplicated = false;
    for (size_t t = 0; t < n_targets; ++t) {
      if (!IsScored(truth[f].targets[t], options)) continue;
      scored = true;
      duplicated = duplicated || on_count[f][t] >= 2;
    }
    dup.frames_with_targets += scored ? 1 : 0;
    dup.frames_with_duplicates += duplicated ? 1 : 0;
  }
  dup.frame_share = dup.frames_with_targets > 0
                        ? static_cast<double>(dup.frames_with_duplicates) / dup.frames_with_targets
                        : kNan;

  const bool flagged = RowsFlagValidity(rows);
  ScoreVectors(truth, rows, assoc, on, options, interval_s, flagged, &out);
  out.valid_vector_rule = ValidVectorRule(options, flagged);
  const std::vector<MotFrame> mot = MotFrames(truth, rows, assoc, on, rows_of_frame, options);
  out.clear_mot = ComputeClearMot(mot);
  for (const MotSwitch& s : out.clear_mot.switch_events) {
    out.targets[s.truth_id].mot_switches.push_back({truth[s.frame].time_s,
                                                    assoc.tracks[s.from_hypothesis].id,
                                                    assoc.tracks[s.to_hypothesis].id});
  }
  out.identity = ComputeIdentityScores(mot);
  for (const Track& track : assoc.tracks) {
    if (track.truth_target < 0 && track.tracking_frames >= options.false_track_min_frames) {
      out.false_track_ids.push_back(track.id);
    }
  }
  out.false_tracks_per_min =
      out.duration_s > 0.0
          ? static_cast<double>(out.false_track_ids.size()) / (out.duration_s / 60.0)
          : kNan;
  return out;
}

}  // namespace lookout
