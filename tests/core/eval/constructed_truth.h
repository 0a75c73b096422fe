#pragma once

// Constructed truth and tracks for the evaluation tests: targets on straight courses, track
// rows exactly on them, for each test to spoil with the error it checks for.
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace lookout::testing_truth {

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

inline std::vector<TruthFrame> Truth(const std::vector<Mover>& movers, double duration_s,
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
inline TrackRow RowOn(const TruthFrame& frame, size_t t, int id,
                      const std::string& state = "tracking") {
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
inline void AddTrack(const std::vector<TruthFrame>& truth, size_t t, int id, int first, int last,
                     std::vector<TrackRow>* rows,
                     const std::function<void(TrackRow*)>& spoil = {}) {
  for (int f = first; f < last; ++f) {
    TrackRow row = RowOn(truth[f], t, id);
    if (spoil) spoil(&row);
    rows->push_back(row);
  }
}

}  // namespace lookout::testing_truth
