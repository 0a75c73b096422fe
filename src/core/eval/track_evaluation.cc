#include "core/eval/track_evaluation.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <Eigen/Core>

namespace lookout {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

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

  void Add(const TrackRow& row, const TruthTarget& truth, double own_speed_kn,
           const TrackEvaluationOptions& options) {
    ++frames;
    position.Add(std::hypot(row.x_m - truth.position_m.x(), row.z_m - truth.position_m.z()));
    range_percent.Add(100.0 * (row.range_m - truth.range_m) / truth.range_m);
    if (truth.speed_kn >= options.min_course_speed_kn) {
      // Wrapped into [-180, 180): 359° against 1° is 2° off.
      const double d = std::fmod(row.course_deg - truth.course_deg, 360.0);
      course.Add(d - 360.0 * std::floor((d + 180.0) / 360.0));
    }
    speed.Add(row.speed_kn - truth.speed_kn);
    cpa.Add(row.cpa_m - TruthCpaM(truth, own_speed_kn));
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
    all.Add(row, target, truth[f].own_speed_kn, options);
    if (truth[f].time_s >= out.first_track_s + options.settle_s) {
      settled.Add(row, target, truth[f].own_speed_kn, options);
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
}

double TruthCpaM(const TruthTarget& target, double own_speed_kn) {
  // Computed here from the truth, not with the tracker's ComputeEncounter: the referee must
  // not share the code it judges.
  const double course_rad = DegToRad(target.course_deg);
  const Eigen::Vector2d velocity_rel_mps =
      kKnotMps * (target.speed_kn * Eigen::Vector2d(std::sin(course_rad), std::cos(course_rad)) -
                  Eigen::Vector2d(0.0, own_speed_kn));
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

  TrackEvaluation out;
  out.duration_s = FrameIntervalS(truth) * static_cast<double>(truth.size());
  out.tracks = static_cast<int>(assoc.tracks.size());
  for (size_t t = 0; t < truth.front().targets.size(); ++t) {
    const std::vector<int> followers = FollowingRows(t, truth, rows, assoc, rows_of_frame);
    out.targets.push_back(EvaluateTarget(t, truth, rows, assoc, followers, options));
    out.id_switches += out.targets.back().id_switches;
    out.missed_targets += out.targets.back().missed ? 1 : 0;
  }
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
