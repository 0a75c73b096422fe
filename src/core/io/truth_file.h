#pragma once

#include "core/geometry/rotation.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Readers of a recording's truth.jsonl (the simulator's ground truth, one JSON object per
// frame; docs/ARCHITECTURE.md "Ground truth"). Both throw lookout::Error naming the file, the
// line and the field when a line is not valid JSON or lacks a field.

// Own-ship attitude per frame, as the left camera saw it at its capture time.
std::vector<Attitude> ReadTruthAttitudes(const std::string& truth_path);

// How much of a vessel one camera sees (sim/frame_renderer.cc).
enum class TruthViewState { kVisible, kPartlyHullDown, kHullDown, kHidden, kOutOfView };
const char* TruthViewStateName(TruthViewState state);  // "visible", "partly_hull_down", ...

struct TruthView {
  TruthViewState state = TruthViewState::kOutOfView;
  std::optional<std::array<double, 4>> box_px;  // u_min, v_min, u_max, v_max, when any pixel
};

// One simulated vessel in one frame. World frame: moves with own ship, Z ahead along own
// heading, X to starboard; course and bearing clockwise from own heading.
struct TruthTarget {
  std::string name;
  std::string type;
  double length_m = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // waterline amidships
  double range_m = 0.0;
  double bearing_deg = 0.0;
  double course_deg = 0.0;       // over ground
  double speed_kn = 0.0;         // over ground
  std::optional<uint32_t> mmsi;  // when it sends AIS
  TruthView left, right;
};

struct TruthFrame {
  int64_t frame = 0;
  double time_s = 0.0;
  double own_speed_kn = 0.0;  // over ground (along +Z in truth files without own_cog_deg)
  // Own ship's true heading (the world frame's Z) and course over ground, and position; empty
  // in truth files written before the simulator had them.
  std::optional<double> own_heading_deg;
  std::optional<double> own_cog_deg;
  std::optional<double> own_rot_deg_per_min;  // rate of turn of the heading
  std::optional<double> own_lat_deg;
  std::optional<double> own_lon_deg;
  std::vector<TruthTarget> targets;  // in the scenario's order, every frame

  // Own velocity over ground in the world frame (X starboard, Z ahead): along the course over
  // ground relative to the heading, or along +Z without them.
  Eigen::Vector2d OwnVelocityMps() const;
};

// Every frame's targets and own speed.
std::vector<TruthFrame> ReadTruthFrames(const std::string& truth_path);

}  // namespace lookout
