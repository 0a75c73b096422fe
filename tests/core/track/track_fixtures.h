#pragma once

#include "core/pipeline/frame_result.h"

#include <cmath>
#include <vector>

namespace lookout::testing {

// A hand-built rig for tracker tests: the dissertation's focal length and baseline.
inline constexpr double kFocalPx = 914.0;
inline constexpr double kBaselineM = 8.14;

// A verified point at world (x, height, z) with the disparity a perfect rig would measure.
inline MeasuredPoint PointAt(double x_m, double height_m, double z_m, int polarity) {
  MeasuredPoint p;
  p.world_m = Eigen::Vector3d(x_m, height_m, z_m);
  p.height_m = height_m;
  p.range_m = std::hypot(x_m, z_m);
  p.bearing_deg = std::fmod(std::atan2(x_m, z_m) * 180.0 / M_PI + 360.0, 360.0);
  p.match.polarity = polarity;
  p.match.disparity_px = static_cast<float>(kFocalPx * kBaselineM / z_m);
  p.left_px =
      Eigen::Vector2d(360.0 + kFocalPx * x_m / z_m, 240.0 - kFocalPx * (height_m - 20.0) / z_m);
  p.match.u = static_cast<int>(std::lround(p.left_px.x()));
  p.match.v = static_cast<int>(std::lround(p.left_px.y()));
  return p;
}

// Points of a ship `length_m` long seen broadside at (x, z): a dark hull on a bright sea, so
// a (-) edge at its left end, a (+) edge at its right end, and superstructure edges between.
inline std::vector<MeasuredPoint> ShipPoints(double x_m, double z_m, double length_m) {
  std::vector<MeasuredPoint> points;
  const int edges = std::max(2, static_cast<int>(length_m / 15.0));
  for (int e = 0; e <= edges; ++e) {
    const double along = -0.5 * length_m + length_m * e / edges;
    const int polarity = e == 0 ? -1 : (e == edges ? 1 : (e % 2 ? 1 : -1));
    for (double h = 3.0; h <= 12.0; h += 1.5)
      points.push_back(PointAt(x_m + along, h, z_m, polarity));
  }
  return points;
}

}  // namespace lookout::testing
