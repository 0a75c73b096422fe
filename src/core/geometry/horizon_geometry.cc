#include "core/geometry/horizon_geometry.h"

#include "core/geometry/earth.h"
#include "core/geometry/rotation.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {

std::optional<double> HorizonRowAt(const Camera& camera, double u) {
  const Eigen::Vector3d to_center = EarthCenterWorld() - camera.center_world();
  const Eigen::Vector3d center_dir = to_center.normalized();
  const double ratio = kEarthRadiusM / to_center.norm();
  const double cos_tangent = std::sqrt(1.0 - ratio * ratio);
  // Positive below the horizon (the ray meets the sea), negative above.
  const auto below = [&](double v) {
    return camera.Unproject(Eigen::Vector2d(u, v)).dot(center_dir) - cos_tangent;
  };
  const double h = camera.intrinsics().height_px;
  double lo = -h, hi = 2.0 * h;
  // Scan coarsely for a sign change first: far outside the image a distortion model may fold.
  const int steps = 48;
  double prev = lo, prev_g = below(lo);
  bool found = false;
  for (int i = 1; i <= steps && !found; ++i) {
    const double v = lo + (hi - lo) * i / steps;
    const double g = below(v);
    if ((prev_g <= 0.0) != (g <= 0.0)) {
      lo = prev;
      hi = v;
      found = true;
    }
    prev = v;
    prev_g = g;
  }
  if (!found) return std::nullopt;
  double g_lo = below(lo);
  for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double g = below(mid);
    if ((g <= 0.0) == (g_lo <= 0.0)) {
      lo = mid;
      g_lo = g;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

HorizonLine ExpectedHorizon(const Camera& camera) {
  HorizonLine line;
  const double u0 = camera.intrinsics().u0;
  const std::optional<double> v = HorizonRowAt(camera, u0);
  const std::optional<double> v_left = HorizonRowAt(camera, u0 - 1.0);
  const std::optional<double> v_right = HorizonRowAt(camera, u0 + 1.0);
  if (!v || !v_left || !v_right) return line;
  line.v_px = *v;
  line.slope = 0.5 * (*v_right - *v_left);
  line.theta_deg = -RadToDeg(std::atan(line.slope));
  line.in_view = line.v_px >= -0.5 && line.v_px <= camera.intrinsics().height_px - 0.5;
  return line;
}

}  // namespace lookout
