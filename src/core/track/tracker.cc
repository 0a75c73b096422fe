#include "core/track/tracker.h"

#include "core/geometry/rotation.h"
#include "core/track/cluster_tracks.h"
#include "core/track/clustering.h"
#include "core/track/hull_centre.h"
#include "core/track/kalman.h"
#include "core/track/ship_grouping.h"
#include "core/track/target_motion.h"
#include "core/track/target_numbers.h"
#include "core/track/target_pairs.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace lookout {
namespace {

constexpr double kInitialVelocitySdMps = 8.0;  // ~16 kn: anything from a buoy to a ferry
constexpr double kOffsetGain = 0.05;           // how fast a member's place on the hull adapts
// A new member is placed from the mean of its first frames before it moves the centre: placed
// from one frame, each newcomer would shift the reference point by its range noise over the
// member count, and with members coming and going the point would wander (110 m in 80 s on a
// ship at 2-2.7 km, a speed 2.5 kn low).
constexpr int kPlaceSettleFrames = 20;
constexpr double kGate1D2 = 10.8;  // chi-square, 1 dof, 99.9 %
constexpr int kConfidenceFrames = 16;
constexpr double kLengthGain = 0.1;
constexpr int kSuppressed = -1;  // cluster track of a cancelled target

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

constexpr double kSpanMemoryS = 5.0;

// A frame's measurement of one ship: the cluster tracks that saw it.
struct ShipMeasurement {
  std::vector<int> members;  // indices into the cluster tracks
  int target = -1;           // index into targets, once assigned
  int group = -1;            // the image group (GroupIntoShips) it came from
};

}  // namespace

const char* TrackStateName(TrackState state) {
  switch (state) {
    case TrackState::kAcquiring:
      return "acquiring";
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kLost:
      return "lost";
  }
  return "?";
}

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
  Eigen::Matrix2d MeasurementCovariance(const Eigen::Vector2d& xz, const TrackerOptions& o) const {
    const double range = std::max(1.0, xz.norm());
    const Eigen::Vector2d along = xz / range;
    const Eigen::Vector2d across(along.y(), -along.x());
    const double sd_along = StereoRangeSd(range, focal_px, baseline_m, o.disparity_sd_px);
    const double sd_across = std::hypot(range * DegToRad(o.bearing_sd_deg), o.centre_sd_m);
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
    target.filter.Update(xz, MeasurementCovariance(xz, o) + extra);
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

// Predicts every target to this frame with own ship's motion since the last: the filters'
// velocities are over ground while own velocity is known, so each target moves by its own
// velocity less own ship's displacement (the mean of both frames' velocities); then the world
// frame turns with own heading, and every target, trail and cluster track with it the other
// way. A change between known and unknown own velocity converts the velocities.
void Tracker::State::FollowOwnShip(const TrackerInput& input, double dt, const TrackerOptions& o) {
  double turn_deg = 0.0;
  if (input.own_heading_deg && own_heading_deg) {
    turn_deg = std::remainder(*input.own_heading_deg - *own_heading_deg, 360.0);
  }
  // Own velocity of this frame in the last frame's axes.
  std::optional<Eigen::Vector2d> now_mps;
  if (input.own_velocity_mps) now_mps = TurnBearing(*input.own_velocity_mps, turn_deg);
  Eigen::Vector2d shift_m = Eigen::Vector2d::Zero();
  if (own_velocity_mps)
    shift_m = 0.5 * dt * (*own_velocity_mps + now_mps.value_or(*own_velocity_mps));
  for (TargetTrack& t : targets) {
    t.filter.Predict(dt, o.acceleration_sd_mps2);
    t.filter.ShiftPosition(-shift_m);
    if (own_velocity_mps && !now_mps) t.filter.ShiftVelocity(-*own_velocity_mps);
    if (!own_velocity_mps && now_mps) t.filter.ShiftVelocity(*now_mps);
    t.updated = false;
    if (turn_deg == 0.0) continue;
    t.filter.Turn(-turn_deg);
    for (auto& [id, place] : t.offsets) place.offset = TurnBearing(place.offset, -turn_deg);
    for (TrailPoint& p : t.out.trail) p.xz_m = TurnBearing(p.xz_m, -turn_deg);
  }
  clusters.Turn(-turn_deg, focal_px);
  own_velocity_mps = input.own_velocity_mps;
  if (input.own_heading_deg) own_heading_deg = input.own_heading_deg;
}

// A group's clusters that a target knows stay with it, even where the image links two
// targets (they merge only once their separation says they are one hull, MergeMovingAsOne:
// one frame's link is as often two ships on one bearing). Clusters no target knows join the
// part of their group nearest in range, when within the within-frame stereo error of it plus
// a hull's beam; the rest (a ship beyond or before the others on that bearing) are gated
// against the targets: those measured this frame by their measured range, the others by their
// prediction; they start new targets when none is near.
void Tracker::State::AssignShips(std::vector<ShipMeasurement>* ships, const TrackerOptions& o) {
  auto& tracks = clusters.tracks();
  std::map<int, int> index_of_id;
  for (int i = 0; i < static_cast<int>(targets.size()); ++i) index_of_id[targets[i].out.id] = i;
  const auto within_frame_sd = [&](double range_m) {
    return StereoRangeSd(range_m, focal_px, baseline_m, o.group_disparity_sd_px);
  };
  const auto median_range = [&](const std::vector<int>& members) {
    std::vector<double> r;
    for (int m : members) r.push_back(tracks[m].xz_m.norm());
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    return r[r.size() / 2];
  };
  std::vector<ShipMeasurement> parts;
  std::map<int, double> measured_range;  // target index -> its part's range this frame
  for (const ShipMeasurement& ship : *ships) {
    std::map<int, std::vector<int>> owned;  // target index -> its members here
    std::vector<int> unowned, leftover;
    for (int m : ship.members) {
      const auto it = index_of_id.find(tracks[m].target_id);
      if (it != index_of_id.end()) {
        owned[it->second].push_back(m);
      } else {
        unowned.push_back(m);
      }
    }
    std::map<int, double> range_of;
    for (const auto& [index, members] : owned) range_of[index] = median_range(members);
    for (int m : unowned) {
      const double r = tracks[m].xz_m.norm();
      double best = o.group_range_sigmas * within_frame_sd(r) + o.merge_along_m;
      int best_index = -1;
      for (const auto& [index, range] : range_of) {
        if (std::abs(r - range) <= best) {
          best = std::abs(r - range);
          best_index = index;
        }
      }
      if (best_index >= 0) {
        owned[best_index].push_back(m);
      } else {
        leftover.push_back(m);
      }
    }
    for (auto& [index, members] : owned) {
      std::sort(members.begin(), members.end());
      parts.push_back({members, index, ship.group});
      measured_range[index] = median_range(members);
    }
    if (!leftover.empty()) parts.push_back({leftover, -1, ship.group});
  }
  *ships = std::move(parts);
  for (ShipMeasurement& ship : *ships) {
    if (ship.target >= 0) continue;
    const Eigen::Vector2d centre = FreshCentre(ship.members);
    const Eigen::Matrix2d r = MeasurementCovariance(centre, o);
    const double extent_m = AcrossExtentM(ship.members, centre.norm());
    const Eigen::Vector2d along = centre.normalized();
    const Eigen::Vector2d across(along.y(), -along.x());
    double best = kGate1D2;
    for (int i = 0; i < static_cast<int>(targets.size()); ++i) {
      const TargetTrack& t = targets[i];
      const Eigen::Vector2d residual = centre - t.filter.position();
      const Eigen::Matrix2d s = t.filter.covariance().topLeftCorner<2, 2>() + r;
      // A ship is an extent, not a point: across the line of sight the group may be any part
      // of it, up to half its width and the gap allowed inside a hull away from its middle
      // (a hard bound: ships abreast farther apart stay apart); along it the ranges agree.
      const auto [span_from, span_to] = RecentSpan(t);
      const double recent_width_m = (span_to - span_from) / focal_px * t.filter.position().norm();
      const double reach = 0.5 * std::max({t.width_m, recent_width_m, extent_m}) + o.group_gap_m +
                           2.0 * std::sqrt(across.dot(s * across));
      if (std::abs(across.dot(residual)) > reach) continue;
      double d2 = std::pow(along.dot(residual), 2) / along.dot(s * along);
      const auto measured = measured_range.find(i);
      if (measured != measured_range.end()) {
        // Measured in this frame: its range now, with the within-frame error only.
        const double limit =
            o.group_range_sigmas * within_frame_sd(centre.norm()) * std::sqrt(2.0) +
            o.merge_along_m;
        d2 = kGate1D2 * std::pow((centre.norm() - measured->second) / limit, 2);
      }
      if (d2 < best) {
        best = d2;
        ship.target = i;
      }
    }
    if (ship.target < 0) ship.target = NewTarget(time_s, centre, TargetOrigin::kAutomatic, o);
  }
}

void Tracker::State::UpdateTargets(std::vector<ShipMeasurement>& ships, const TrackerOptions& o) {
  auto& tracks = clusters.tracks();
  // Ships assigned to the same target are measured together.
  std::map<int, std::vector<int>> members_of;
  for (TargetTrack& t : targets) t.groups.clear();
  for (const ShipMeasurement& ship : ships) {
    if (ship.target < 0) continue;
    auto& m = members_of[ship.target];
    m.insert(m.end(), ship.members.begin(), ship.members.end());
    targets[ship.target].groups.push_back(ship.group);
  }
  for (auto& [index, members] : members_of) {
    TargetTrack& target = targets[index];
    const bool fresh = target.updates == 0 && target.last_update_s == time_s;
    bool known = false;
    std::vector<char> inlier;
    const Eigen::Vector2d centre = Centre(target, members, o, &known, &inlier);
    target.measured_s = time_s;
    target.measured_xz = centre;
    target.measured_span = LevelledSpan(members);
    if (fresh) {
      target.updated = true;
      target.updates = 1;
    } else if (known) {
      Measure(target, centre, time_s, o);
    } else {
      const double half = 0.5 * std::max(target.width_m, AcrossExtentM(members, centre.norm()));
      Measure(target, centre, time_s, o, Across(centre, half));
    }
    // Each member's place on the ship, learnt against this frame's measured centre (never
    // against the filter's estimate: that feedback would let the estimate confirm itself).
    // Settled inliers move by equal shares of their disagreement with the plain mean, which
    // sums to zero: the reference point stays where it is. New members are placed at the mean
    // of what their first frames say, and settle.
    for (size_t i = 0; i < members.size(); ++i) {
      ClusterTrack& t = tracks[members[i]];
      t.target_id = target.out.id;
      const Eigen::Vector2d offset = t.xz_m - centre;
      auto [it, inserted] = target.offsets.emplace(t.id, HullPlace{offset, 1});
      HullPlace& place = it->second;
      if (inserted) continue;
      if (!place.settled()) {
        place.offset += (offset - place.offset) / (place.samples + 1.0);
        ++place.samples;
      } else if (inlier[i]) {
        place.offset += kOffsetGain * (offset - place.offset);
      }
    }
    DescribeExtent(target, members);
  }
  ForgetGoneClusters();
  RecordPairs(o);
}

// The separation of every two targets measured in this frame that might be one hull, for
// MergeMovingAsOne.
void Tracker::State::RecordPairs(const TrackerOptions& o) {
  for (size_t i = 0; i < targets.size(); ++i) {
    const TargetTrack& a = targets[i];
    if (a.measured_s != time_s || a.out.id <= 0) continue;
    for (size_t j = i + 1; j < targets.size(); ++j) {
      const TargetTrack& b = targets[j];
      if (b.measured_s != time_s || b.out.id <= 0) continue;
      const Eigen::Vector2d d = b.measured_xz - a.measured_xz;
      const Eigen::Vector2d along = (a.measured_xz + b.measured_xz).normalized();
      const Eigen::Vector2d across(along.y(), -along.x());
      const double range = 0.5 * (a.measured_xz.norm() + b.measured_xz.norm());
      const double gap_px = std::max(b.measured_span.first - a.measured_span.second,
                                     a.measured_span.first - b.measured_span.second);
      const double extent_px = std::max(a.measured_span.second, b.measured_span.second) -
                               std::min(a.measured_span.first, b.measured_span.first);
      PairSample sample;
      sample.time_s = time_s;
      sample.along_m = along.dot(d);
      sample.across_m = across.dot(d);
      sample.gap_m = gap_px / focal_px * range;
      sample.extent_m = extent_px / focal_px * range;
      if (sample.gap_m > 2.0 * o.merge_gap_m || sample.extent_m > 2.0 * o.max_ship_length_m)
        continue;
      for (int g : a.groups) {
        sample.connected |= std::find(b.groups.begin(), b.groups.end(), g) != b.groups.end();
      }
      pairs.Add(a.out.id, b.out.id, sample);
    }
  }
  pairs.Forget(time_s);
}

void Tracker::State::DescribeExtent(TargetTrack& target, const std::vector<int>& members) {
  const auto& tracks = clusters.tracks();
  double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
  for (int m : members) {
    const ClusterTrack& t = tracks[m];
    u_min = std::min(u_min, t.last.u_min_px);
    u_max = std::max(u_max, t.last.u_max_px);
    v_min = std::min(v_min, t.last.v_min_px);
    v_max = std::max(v_max, t.last.v_max_px);
  }
  const auto [lev_min, lev_max] = LevelledSpan(members);
  const double centre_u = CentreColumn(target);
  target.spans.emplace_back(time_s, lev_min - centre_u, lev_max - centre_u);
  target.hull.MeasureAcross((0.5 * (lev_min + lev_max) - centre_u) / focal_px *
                            target.filter.position().norm());
  while (!target.spans.empty() && std::get<0>(target.spans.front()) < time_s - kSpanMemoryS) {
    target.spans.pop_front();
  }
  target.out.u_min_px = u_min;
  target.out.u_max_px = u_max;
  target.out.v_min_px = v_min;
  target.out.v_max_px = v_max;
  // Length from the extent across the line of sight, corrected for the aspect once the
  // course is known (a ship end-on shows only its beam).
  const double across_m = (lev_max - lev_min) / focal_px * target.filter.position().norm();
  target.width_m =
      target.width_m > 0.0 ? target.width_m + kLengthGain * (across_m - target.width_m) : across_m;
  double length = across_m;
  if (target.out.state == TrackState::kTracking && std::isfinite(target.out.course_deg) &&
      target.out.speed_kn > 1.0) {
    const double aspect = DegToRad(target.out.course_deg - target.out.bearing_deg);
    length = across_m / std::max(0.3, std::abs(std::sin(aspect)));
  }
  target.out.length_m = target.out.length_m > 0.0
                            ? target.out.length_m + kLengthGain * (length - target.out.length_m)
                            : length;
}

// Places of clusters that are gone are forgotten.
void Tracker::State::ForgetGoneClusters() {
  std::set<int> alive;
  for (const ClusterTrack& t : clusters.tracks()) alive.insert(t.id);
  for (TargetTrack& target : targets) {
    for (auto it = target.offsets.begin(); it != target.offsets.end();) {
      it = alive.count(it->first) ? std::next(it) : target.offsets.erase(it);
    }
  }
}

// Bow and stern of a long hull with nothing between them start as two targets; once their
// separation over merge_window_s says they are one hull (JudgePair), the younger's clusters go
// to the older, whose centre moves to the middle of both. Their separation is judged, not
// their velocities: at 2 km each filter needs tens of seconds to know its own velocity to
// 1 m/s, while the frame-by-frame separation of two clusters of one frame at one range is
// free of the vibration and most of the range error they share. Once both velocities are
// known, a difference between them vetoes.
void Tracker::State::MergeMovingAsOne(const TrackerOptions& o) {
  for (TargetTrack& older : targets) {
    for (TargetTrack& younger : targets) {
      if (&older == &younger || older.out.id <= 0 || younger.out.id <= 0) continue;
      if (younger.out.first_seen_s < older.out.first_seen_s ||
          (younger.out.first_seen_s == older.out.first_seen_s && younger.out.id < older.out.id)) {
        continue;
      }
      if (older.measured_s != time_s || younger.measured_s != time_s ||
          younger.out.origin == TargetOrigin::kManual ||
          time_s - younger.out.first_seen_s < o.merge_after_s) {
        continue;
      }
      const auto* history = pairs.Find(std::min(older.out.id, younger.out.id),
                                       std::max(older.out.id, younger.out.id));
      if (history == nullptr) continue;
      const Eigen::Vector2d a = older.measured_xz, b = younger.measured_xz;
      const double range = 0.5 * (a.norm() + b.norm());
      const double pair_sd =
          std::sqrt(2.0) * StereoRangeSd(range, focal_px, baseline_m, o.group_disparity_sd_px);
      // A hull at an aspect off the beam puts part of its length along the line of sight, the
      // more the nearer end-on: taken at the most end-on aspect within the course's s.d., once
      // that is within merge_aspect_course_sd_deg (off by default: in dense traffic ships on
      // parallel courses one behind the other on a bearing merged).
      HullAspect hull;
      const Target& known = older.out;
      if (known.state != TrackState::kAcquiring && std::isfinite(known.course_sd_deg) &&
          known.course_sd_deg <= o.merge_aspect_course_sd_deg &&
          known.speed_kn >= o.vector_course_speed_kn) {
        const double aspect = std::remainder(known.bearing_deg + 180.0 - known.course_deg, 360.0);
        const double off_end_on =
            DegToRad(std::max(5.0, 90.0 - std::abs(std::abs(aspect) - 90.0) - known.course_sd_deg));
        hull.along_per_across = std::cos(off_end_on) / std::sin(off_end_on);
        hull.along_max_m = o.max_ship_length_m * std::cos(off_end_on);
      }
      const PairJudgement judged = JudgePair(*history, time_s, pair_sd, hull, o);
      if (!judged.one_ship) continue;
      const auto velocity_sd = [](const TargetTrack& t) {
        return std::sqrt(t.filter.covariance().bottomRightCorner<2, 2>().trace());
      };
      if (velocity_sd(older) <= o.merge_speed_mps && velocity_sd(younger) <= o.merge_speed_mps &&
          (older.filter.velocity() - younger.filter.velocity()).norm() > 2.0 * o.merge_speed_mps)
        continue;
      // Weighted by how many clusters each holds: the middle of the ship seen so far.
      const Eigen::Vector2d pa = older.filter.position(), pb = younger.filter.position();
      const double wa = std::max<size_t>(1, older.offsets.size()),
                   wb = std::max<size_t>(1, younger.offsets.size());
      older.filter.ShiftPosition((wa * pa + wb * pb) / (wa + wb) - pa);
      for (ClusterTrack& c : clusters.tracks()) {
        if (c.target_id == younger.out.id) c.target_id = older.out.id;
      }
      older.offsets.clear();  // relearned against the new centre next frame
      older.out.u_min_px = std::min(older.out.u_min_px, younger.out.u_min_px);
      older.out.u_max_px = std::max(older.out.u_max_px, younger.out.u_max_px);
      older.out.v_min_px = std::min(older.out.v_min_px, younger.out.v_min_px);
      older.out.v_max_px = std::max(older.out.v_max_px, younger.out.v_max_px);
      // Both references moved: their separations from others start afresh.
      pairs.Remove(younger.out.id);
      pairs.Remove(older.out.id);
      younger.out.id = -younger.out.id;
    }
  }
}

void Tracker::State::ApplyManual(const std::vector<ManualMeasurement>& manual,
                                 const TrackerOptions& o) {
  for (const ManualMeasurement& m : manual) {
    if (!m.found) continue;
    for (TargetTrack& target : targets) {
      if (target.out.id != m.id) continue;
      Measure(target, m.xz_m, time_s, o);
      if (target.out.u_max_px <= target.out.u_min_px) {
        target.out.u_min_px = target.out.u_max_px = m.left_px.x();
        target.out.v_min_px = target.out.v_max_px = m.left_px.y();
      }
    }
  }
}

void Tracker::State::Publish(const TrackerInput& input, const TrackerOptions& o) {
  // Life cycle: unconfirmed targets that fade are dropped quietly; confirmed ones are lost,
  // then dropped and their numbers freed.
  for (TargetTrack& t : targets) {
    if (t.out.id <= 0) continue;
    t.recent = (t.recent << 1) | (t.updated ? 1u : 0u);
    const double silent_s = time_s - t.last_update_s;
    if (t.out.state == TrackState::kAcquiring) {
      if (silent_s > o.lost_after_s) {
        t.out.id = -t.out.id;
      } else if (time_s - t.out.first_seen_s >= o.confirm_s && t.updates >= 3) {
        t.out.state = TrackState::kTracking;
      }
    } else if (silent_s > o.lost_after_s + o.drop_after_s) {
      t.out.id = -t.out.id;
    } else {
      t.out.state = silent_s > o.lost_after_s ? TrackState::kLost : TrackState::kTracking;
    }
  }
  for (const TargetTrack& t : targets) {
    if (t.out.id >= 0) continue;
    numbers.Release(-t.out.id);
    pairs.Remove(-t.out.id);
  }
  for (ClusterTrack& c : clusters.tracks()) {
    const bool gone = std::none_of(targets.begin(), targets.end(),
                                   [&](const TargetTrack& t) { return t.out.id == c.target_id; });
    if (gone && c.target_id > 0) c.target_id = 0;
  }
  targets.erase(std::remove_if(targets.begin(), targets.end(),
                               [](const TargetTrack& t) { return t.out.id <= 0; }),
                targets.end());

  published.clear();
  for (TargetTrack& t : targets) {
    t.out.time_s = time_s;
    // The hull's direction is its course over ground once the vector is valid (last frame's
    // verdict) and it moves; without own ship's velocity the filter's is relative: none.
    std::optional<Eigen::Vector2d> hull_direction;
    const Eigen::Vector2d v = t.filter.velocity();
    if (input.own_velocity_mps && t.out.vector_valid && v.norm() > kKnotMps) {
      hull_direction = v.normalized();
      t.hull.LearnAlongHull(t.filter.position(), *hull_direction);
    }
    const Eigen::Vector2d centre_offset = t.hull.Offset(t.filter.position(), hull_direction);
    DescribeMotion(t.filter, input.own_velocity_mps, t.out.state != TrackState::kAcquiring,
                   centre_offset, &t.out);
    t.out.vector_valid = VectorValid(t.out, o);
    t.out.aspect_deg = t.out.vector_valid
                           ? std::remainder(t.out.bearing_deg + 180.0 - t.out.course_deg, 360.0)
                           : std::numeric_limits<double>::quiet_NaN();
    const int recent_hits = __builtin_popcount(t.recent & ((1u << kConfidenceFrames) - 1u));
    const double frames = std::min<double>(kConfidenceFrames, std::max(1, t.updates));
    t.out.confidence = std::min(1.0, recent_hits / frames) *
                       std::min(1.0, t.updates / static_cast<double>(kConfidenceFrames));
    if (t.updated && time_s >= t.next_trail_s && o.trail_points > 0) {
      t.out.trail.push_back({time_s, t.out.xz_m});
      if (static_cast<int>(t.out.trail.size()) > o.trail_points)
        t.out.trail.erase(t.out.trail.begin());
      t.next_trail_s = time_s + o.trail_interval_s;
    }
    published.push_back(t.out);
  }
  std::sort(published.begin(), published.end(),
            [](const Target& a, const Target& b) { return a.id < b.id; });
}

Tracker::Tracker(double focal_px, double baseline_m) : state_(std::make_unique<State>()) {
  state_->focal_px = focal_px;
  state_->baseline_m = baseline_m;
}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

void Tracker::Reset() {
  const double f = state_->focal_px, b = state_->baseline_m;
  state_ = std::make_unique<State>();
  state_->focal_px = f;
  state_->baseline_m = b;
}

const std::vector<Target>& Tracker::targets() const { return state_->published; }

TrackerOutput Tracker::Update(const TrackerInput& input, const TrackerOptions& options) {
  options.Check();
  State& s = *state_;
  const double dt = s.started ? input.time_s - s.time_s : 0.0;
  s.started = true;
  s.time_s = input.time_s;
  s.FollowOwnShip(input, dt, options);
  static const std::vector<MeasuredPoint> kNoPoints;
  std::vector<FrameCluster> frame_clusters =
      ClusterPoints(input.points ? *input.points : kNoPoints, s.focal_px, options.cluster);
  s.clusters.Update(&frame_clusters, input.time_s, options);

  std::vector<int> candidates;
  const auto& tracks = s.clusters.tracks();
  for (int i = 0; i < static_cast<int>(tracks.size()); ++i) {
    if (tracks[i].hit && tracks[i].confirmed && tracks[i].target_id != kSuppressed)
      candidates.push_back(i);
  }
  std::vector<ShipMeasurement> ships;
  for (auto& group : GroupIntoShips(tracks, candidates, s.focal_px, s.baseline_m, options)) {
    ships.push_back({std::move(group), -1, static_cast<int>(ships.size())});
  }
  s.AssignShips(&ships, options);
  s.UpdateTargets(ships, options);
  s.MergeMovingAsOne(options);
  if (input.manual) s.ApplyManual(*input.manual, options);
  s.Publish(input, options);

  TrackerOutput out;
  out.clusters.reserve(frame_clusters.size());
  for (const FrameCluster& fc : frame_clusters) out.clusters.push_back(fc.cluster);
  out.targets = s.published;
  return out;
}

int Tracker::StartManualTarget(double time_s, const Eigen::Vector2d& xz_m) {
  State& s = *state_;
  const int index = s.NewTarget(time_s, xz_m, TargetOrigin::kManual, TrackerOptions{});
  if (index < 0) return 0;
  s.targets[index].updates = 1;
  s.targets[index].out.time_s = time_s;
  return s.targets[index].out.id;
}

bool Tracker::MakeManual(int id) {
  for (TargetTrack& t : state_->targets) {
    if (t.out.id == id) {
      t.out.origin = TargetOrigin::kManual;
      return true;
    }
  }
  return false;
}

void Tracker::Cancel(int id) {
  State& s = *state_;
  for (TargetTrack& t : s.targets) {
    if (t.out.id != id) continue;
    s.numbers.Release(id);
    s.pairs.Remove(id);
    // Its clusters must not start a new target at once: the officer cancelled it.
    for (ClusterTrack& c : s.clusters.tracks()) {
      if (c.target_id == id) c.target_id = kSuppressed;
    }
    t.out.id = 0;
  }
  s.targets.erase(std::remove_if(s.targets.begin(), s.targets.end(),
                                 [](const TargetTrack& t) { return t.out.id == 0; }),
                  s.targets.end());
  s.published.erase(std::remove_if(s.published.begin(), s.published.end(),
                                   [id](const Target& t) { return t.id == id; }),
                    s.published.end());
}

void Tracker::CancelAll() {
  std::vector<int> ids;
  for (const TargetTrack& t : state_->targets) ids.push_back(t.out.id);
  for (int id : ids) Cancel(id);
}

}  // namespace lookout
