// The tracker's closing step: one hull's targets merged, manual targets, the targets published.
#include "core/track/tracker_state.h"

namespace lookout {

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

}  // namespace lookout
