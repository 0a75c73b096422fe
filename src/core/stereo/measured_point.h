#pragma once

#include "core/stereo/ssd_matcher.h"

#include <Eigen/Core>

namespace lookout {

// A verified point measured in 3D: the measurement's output and the tracker's input.
struct MeasuredPoint {
  StereoMatch match;         // in rectified image coordinates
  Eigen::Vector2d left_px;   // the same point in the original left image
  Eigen::Vector3d world_m;   // world frame (ch. 7): X starboard, Y up, Z ahead
  double range_m = 0.0;      // horizontal distance from own ship
  double height_m = 0.0;     // above the sea surface
  double bearing_deg = 0.0;  // clockwise from ahead, [0, 360)
};

}  // namespace lookout
