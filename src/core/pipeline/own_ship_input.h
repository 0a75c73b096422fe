#pragma once

#include "core/geometry/rotation.h"
#include "core/nav/ais_targets.h"
#include "core/nav/nmea_data.h"

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// What the pipeline knows about own ship for one frame, from its navigation sensors (nav.nmea,
// a live NMEA input), the simulator's truth or the user (OwnShipSource, own_ship_setup.h). Each
// quantity is empty when it is unknown or stale. (The navigation layer's own-ship state, from
// which this is taken, is nav's OwnShipState.)
struct OwnShipInput {
  // Roll and pitch from an IMU (or the simulator's truth); without it they are measured from
  // the sea-sky line (MotionOptions).
  std::optional<Attitude> attitude;
  // Velocity over ground in the world frame (X starboard, Z ahead), m/s: SOG along COG less the
  // heading. Targets' true course and speed come from it; empty: targets' motion is relative
  // only (Target::true_motion_valid false).
  std::optional<Eigen::Vector2d> velocity_mps;
  std::optional<double> heading_deg;  // true; its changes turn the world frame (the tracker)
  std::optional<double> cog_deg;      // true course over ground
  std::optional<double> sog_kn;       // speed over ground
  // Rate of turn of the heading, positive to starboard: the turn between the two cameras'
  // capture times is taken out of the right camera's rotation (Pipeline::ProcessFrame).
  std::optional<double> rot_deg_per_min;
  std::optional<LatLon> position;
  // Seconds of the UTC day at the capture time: the GNSS's time carried on by the steady clock
  // (the TTM's time of measurement).
  std::optional<double> utc_s;
  std::string heading_source;  // the sentence it came from ("HEHDT"), or "truth", "given"
  // The AIS stations received up to the frame on the same navigation input, dead-reckoned to
  // its capture time (nav's AisTargetTable); the pipeline's fusion stage places and pairs them
  // (FrameResult::ais), and FrameResult::own_ship has this emptied.
  std::vector<AisTarget> ais_targets;
};

}  // namespace lookout
