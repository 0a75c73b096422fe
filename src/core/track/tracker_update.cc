// The tracker's measurement step: own ship's motion, ships to targets, centres, extents and
// the separations of target pairs.
#include "core/track/tracker_state.h"

namespace lookout {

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

}  // namespace lookout
