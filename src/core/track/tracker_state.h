#pragma once

// The tracker's inner state (Tracker::State) and the per-target record it keeps, shared by
// tracker.cc (the public operations), tracker_update.cc (own ship's motion, ships to targets,
// centres and extents) and tracker_publish.cc (merges, manual targets, the published targets).
// Not part of the layer's interface: only those files include it.

#include "core/geometry/rotation.h"
#include "core/track/cluster_tracks.h"
#include "core/track/clustering.h"
#include "core/track/hull_centre.h"
#include "core/track/kalman.h"
#include "core/track/ship_grouping.h"
#include "core/track/target_motion.h"
#include "core/track/target_numbers.h"
#include "core/track/target_pairs.h"
#include "core/track/tracker.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace lookout {

inline constexpr double kInitialVelocitySdMps = 8.0;  // ~16 kn: anything from a buoy to a ferry
inline constexpr double kOffsetGain = 0.05;  // how fast a member's place on the hull adapts
// A new member is placed from the mean of its first frames before it moves the centre: placed
// from one frame, each newcomer would shift the reference point by its range noise over the
// member count, and with members coming and going the point would wander (110 m in 80 s on a
// ship at 2-2.7 km, a speed 2.5 kn low).
inline constexpr int kPlaceSettleFrames = 20;
inline constexpr double kGate1D2 = 10.8;  // chi-square, 1 dof, 99.9 %
inline constexpr int kConfidenceFrames = 16;
inline constexpr double kLengthGain = 0.1;
inline constexpr int kSuppressed = -1;  // cluster track of a cancelled target

// A member cluster's place on the hull, from the reference point.
struct HullPlace {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  int samples = 0;  // frames it was learnt over
  bool settled() const { return samples >= kPlaceSettleFrames; }
};

struct TargetTrack {
  Target out;
  ConstantVelocityKalman filter;
  double last_update_s = 0.0;
  std::map<int, HullPlace> offsets;  // member cluster track -> its place on the hull
  unsigned recent = 0;               // one bit per frame, set when measured
  int updates = 0;
  double next_trail_s = 0.0;
  bool updated = false;  // in the current frame
  double width_m = 0.0;  // apparent width across the line of sight, smoothed
  HullCentre hull;       // where its centre lies from the filter's reference point
  // Levelled columns the target's clusters spanned in recent frames, relative to its centre's
  // column: a group seen anywhere on that span belongs to it even if those clusters are gone.
  std::deque<std::tuple<double, double, double>> spans;  // time, from, to
  // This frame's measurement, for the separations of target pairs (TargetPairs).
  double measured_s = -1.0;  // time of the last measurement
  Eigen::Vector2d measured_xz = Eigen::Vector2d::Zero();
  std::pair<double, double> measured_span{0.0, 0.0};  // levelled columns
  std::vector<int> groups;                            // image groups it was measured in
};

inline constexpr double kSpanMemoryS = 5.0;

// A frame's measurement of one ship: the cluster tracks that saw it.
struct ShipMeasurement {
  std::vector<int> members;  // indices into the cluster tracks
  int target = -1;           // index into targets, once assigned
  int group = -1;            // the image group (GroupIntoShips) it came from
};

struct Tracker::State {
  double focal_px = 1.0;
  double baseline_m = 1.0;
  ClusterTracks clusters;
  std::vector<TargetTrack> targets;
  TargetNumbers numbers;
  TargetPairs pairs;
  std::vector<Target> published;
  double time_s = 0.0;
  bool started = false;
  // Own ship in the last frame: the filters' velocities are over ground while its velocity is
  // known, relative otherwise.
  std::optional<Eigen::Vector2d> own_velocity_mps;
  std::optional<double> own_heading_deg;

  // Covariance of a stereo position measurement at xz: range along the line of sight,
  // bearing across it.
  // `width_m`: the target's apparent width across the line of sight (0: not known yet).
  Eigen::Matrix2d MeasurementCovariance(const Eigen::Vector2d& xz, const TrackerOptions& o,
                                        double width_m = 0.0) const {
    const double range = std::max(1.0, xz.norm());
    const Eigen::Vector2d along = xz / range;
    const Eigen::Vector2d across(along.y(), -along.x());
    const double sd_along = StereoRangeSd(range, focal_px, baseline_m, o.disparity_sd_px);
    const double centre_sd =
        width_m > 0.0 ? std::min(o.centre_sd_m, o.centre_sd_share * width_m) : o.centre_sd_m;
    const double sd_across = std::hypot(range * DegToRad(o.bearing_sd_deg), centre_sd);
    return sd_along * sd_along * along * along.transpose() +
           sd_across * sd_across * across * across.transpose();
  }

  // Covariance sd² along the across-line-of-sight direction at xz.
  static Eigen::Matrix2d Across(const Eigen::Vector2d& xz, double sd_m) {
    const Eigen::Vector2d along = xz.normalized();
    const Eigen::Vector2d across(along.y(), -along.x());
    return sd_m * sd_m * across * across.transpose();
  }

  // Levelled columns a group of cluster tracks spans.
  std::pair<double, double> LevelledSpan(const std::vector<int>& members) const {
    const auto& tracks = clusters.tracks();
    double from = 1e300, to = -1e300;
    for (int m : members) {
      from = std::min(from, tracks[m].position.u - tracks[m].half_width);
      to = std::max(to, tracks[m].position.u + tracks[m].half_width);
    }
    return {from, to};
  }

  // Width of a group across the line of sight, in metres at its range.
  double AcrossExtentM(const std::vector<int>& members, double range_m) const {
    const auto [from, to] = LevelledSpan(members);
    return (to - from) / focal_px * range_m;
  }

  // The ship's centre seen by a group that no target knows: midway between its outermost
  // clusters across the line of sight, at their mean range weighted by points.
  Eigen::Vector2d FreshCentre(const std::vector<int>& members) const {
    const auto& tracks = clusters.tracks();
    double range_sum = 0.0, weight = 0.0;
    for (int m : members) {
      range_sum += tracks[m].last.points * tracks[m].xz_m.norm();
      weight += tracks[m].last.points;
    }
    const auto [from, to] = LevelledSpan(members);
    const double bearing = 0.5 * (from + to) / focal_px;
    const double range = range_sum / weight;
    return range * Eigen::Vector2d(std::sin(bearing), std::cos(bearing));
  }

  // The centre as the members that the target already knows place it, each at its learnt
  // place on the ship: their plain mean, so that learning the places against it (below)
  // leaves their common part unchanged; only the settled places count once there are any
  // (kPlaceSettleFrames). Members that disagree with the others' median by more than
  // group_range_sigmas of the stereo error (a mismatch that joined the group) are left out
  // and not marked in `inlier`; unsettled places are marked, to go on learning. Fresh, and
  // flagged so, when the target knows none.
  Eigen::Vector2d Centre(const TargetTrack& target, const std::vector<int>& members,
                         const TrackerOptions& o, bool* known, std::vector<char>* inlier) const {
    const auto& tracks = clusters.tracks();
    inlier->assign(members.size(), 0);
    std::vector<const HullPlace*> places(members.size(), nullptr);
    bool any_settled = false;
    for (size_t i = 0; i < members.size(); ++i) {
      const auto it = target.offsets.find(tracks[members[i]].id);
      if (it == target.offsets.end()) continue;
      places[i] = &it->second;
      any_settled = any_settled || it->second.settled();
    }
    std::vector<Eigen::Vector2d> estimates(members.size());
    std::vector<double> xs, zs;
    for (size_t i = 0; i < members.size(); ++i) {
      if (!places[i]) continue;
      (*inlier)[i] = 1;
      if (any_settled && !places[i]->settled()) continue;  // learns, but does not move it yet
      estimates[i] = tracks[members[i]].xz_m - places[i]->offset;
      xs.push_back(estimates[i].x());
      zs.push_back(estimates[i].y());
    }
    *known = !xs.empty();
    if (!*known) return FreshCentre(members);
    std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    const Eigen::Vector2d median(xs[xs.size() / 2], zs[zs.size() / 2]);
    const double limit = o.group_range_sigmas *
                         StereoRangeSd(median.norm(), focal_px, baseline_m, o.disparity_sd_px);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (size_t i = 0; i < members.size(); ++i) {
      if (!(*inlier)[i] || (any_settled && !places[i]->settled())) continue;
      if ((estimates[i] - median).norm() > limit) {
        (*inlier)[i] = 0;
        continue;
      }
      sum += estimates[i];
      ++count;
    }
    return count > 0 ? Eigen::Vector2d(sum / count) : median;
  }

  // Levelled column of a target's estimated centre.
  double CentreColumn(const TargetTrack& t) const {
    const Eigen::Vector2d p = t.filter.position();
    return focal_px * std::atan2(p.x(), p.y());
  }

  // Levelled columns a target spanned in recent frames, placed at its predicted centre.
  std::pair<double, double> RecentSpan(const TargetTrack& t) const {
    double from = 0.0, to = 0.0;
    for (const auto& [time, a, b] : t.spans) {
      from = std::min(from, a);
      to = std::max(to, b);
    }
    const double c = CentreColumn(t);
    return {c + from, c + to};
  }

  int NewTarget(double time_s, const Eigen::Vector2d& xz, TargetOrigin origin,
                const TrackerOptions& o) {
    const int id = numbers.Take();
    if (id == 0) return -1;
    TargetTrack t;
    t.out.id = id;
    t.out.origin = origin;
    t.out.first_seen_s = time_s;
    // At rest relative to own ship until measured, whether over ground or relative.
    t.filter.Init(xz, MeasurementCovariance(xz, o), kInitialVelocitySdMps,
                  own_velocity_mps.value_or(Eigen::Vector2d::Zero()));
    t.last_update_s = time_s;
    t.next_trail_s = time_s;
    targets.push_back(t);
    return static_cast<int>(targets.size()) - 1;
  }

  void Measure(TargetTrack& target, const Eigen::Vector2d& xz, double time_s,
               const TrackerOptions& o, const Eigen::Matrix2d& extra = Eigen::Matrix2d::Zero()) {
    // The width counts once measured over a few frames: a ship's first clusters are often a
    // part of it, and a small width would make the filter trust a jumping middle.
    const double width_m = target.updates >= kConfidenceFrames ? target.width_m : 0.0;
    target.filter.Update(xz, MeasurementCovariance(xz, o, width_m) + extra);
    target.last_update_s = time_s;
    if (!target.updated) {
      target.updated = true;
      ++target.updates;
    }
  }

  void FollowOwnShip(const TrackerInput& input, double dt, const TrackerOptions& o);
  void AssignShips(std::vector<ShipMeasurement>* ships, const TrackerOptions& o);
  void UpdateTargets(std::vector<ShipMeasurement>& ships, const TrackerOptions& o);
  void DescribeExtent(TargetTrack& target, const std::vector<int>& members);
  void RecordPairs(const TrackerOptions& o);
  void ForgetGoneClusters();
  void MergeMovingAsOne(const TrackerOptions& o);
  void ApplyManual(const std::vector<ManualMeasurement>& manual, const TrackerOptions& o);
  void Publish(const TrackerInput& input, const TrackerOptions& o);
};

}  // namespace lookout
