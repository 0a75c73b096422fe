#pragma once

#include "core/calib/surveyed_points.h"
#include "core/geometry/rig.h"
#include "core/util/random_draws.h"

#include <random>
#include <vector>

#include <Eigen/Dense>

namespace lookout::testing {

// The dissertation's rig (720x480, 43°, 8.14 m, 20 m up) with each camera turned by a few
// tenths of a degree and the lens of `distortion`.
inline StereoRig CalibrationTruthRig(const Distortion& distortion = {}) {
  StereoRig rig = MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(720, 480, 43.0));
  rig.left.phi_deg = Eigen::Vector3d(0.31, -0.42, 0.17);
  rig.right.phi_deg = Eigen::Vector3d(-0.22, 0.36, -0.28);
  rig.left.intrinsics.u0 += 3.2;
  rig.right.intrinsics.v0 -= 2.1;
  rig.right.intrinsics.alpha_u *= 1.004;
  rig.left.distortion = rig.right.distortion = distortion;
  return rig;
}

// Surveyed landmarks of a harbour: marks on piers, buildings, buoys and masts from 30 m to
// 1.5 km ahead, spread over the image of `camera` (placed in the ship frame) with a margin,
// pixels exact plus Gaussian noise of noise_px.
inline std::vector<SurveyedPoint> HarbourLandmarks(const RigCamera& camera, int count,
                                                   double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_px);
  const Camera cam = camera.InShip();
  const Intrinsics& in = camera.intrinsics;
  std::vector<SurveyedPoint> points;
  while (static_cast<int>(points.size()) < count) {
    // Log-uniform distance, so near and far marks are both well represented.
    const double range = 30.0 * std::pow(50.0, unit(rng));
    const double row = unit(rng);  // first, as gcc drew the pair (core/util/random_draws.h)
    const Eigen::Vector2d px(20 + unit(rng) * (in.width_px - 40), 20 + row * (in.height_px - 40));
    const Eigen::Vector3d ray = cam.Unproject(px);
    const Eigen::Vector3d p = camera.position_ship_m + range * ray;
    if (p.y() < 0.5 || p.y() > 60.0) continue;  // on the surface or up to a tall mast
    SurveyedPoint s;
    s.name = "L" + std::to_string(points.size() + 1);
    s.position_m = p;
    s.pixel = *cam.Project(p) + DrawVector2(noise, rng);
    points.push_back(s);
  }
  return points;
}

// Least-squares intersection of the two cameras' rays through a pixel pair (ship frame).
inline Eigen::Vector3d IntersectRays(const StereoRig& rig, const Eigen::Vector2d& left_px,
                                     const Eigen::Vector2d& right_px) {
  const Camera l = rig.left.InShip(), r = rig.right.InShip();
  const Eigen::Vector3d dl = l.Unproject(left_px), dr = r.Unproject(right_px);
  Eigen::Matrix<double, 3, 2> a;
  a << dl, -dr;
  const Eigen::Vector2d t = a.colPivHouseholderQr().solve(r.center_world() - l.center_world());
  return 0.5 * (l.center_world() + t(0) * dl + r.center_world() + t(1) * dr);
}

// RMS range error (m) of points at `range_m` across the common view, seen exactly by `truth`
// and triangulated with `calibrated`: the range error the calibration alone causes.
inline double CalibrationRangeErrorM(const StereoRig& truth, const StereoRig& calibrated,
                                     double range_m) {
  double sum = 0.0;
  int n = 0;
  for (double bearing_deg = -15; bearing_deg <= 15; bearing_deg += 3) {
    const double b = bearing_deg * M_PI / 180;
    const Eigen::Vector3d p(range_m * std::sin(b), 15.0, range_m * std::cos(b));
    const auto pl = truth.left.InShip().Project(p);
    const auto pr = truth.right.InShip().Project(p);
    if (!pl || !pr) continue;
    const Eigen::Vector3d q = IntersectRays(calibrated, *pl, *pr);
    const double e = std::hypot(q.x(), q.z()) - std::hypot(p.x(), p.z());
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / std::max(n, 1));
}

}  // namespace lookout::testing

namespace lookout::testing {

// Error (deg) of the horizontal direction of the ray through the image centre: the yaw that
// ranging depends on. φy alone trades against u0 in a calibration that estimates both.
inline double CenterBearingErrorDeg(const RigCamera& truth, const RigCamera& calibrated) {
  const Eigen::Vector2d c((truth.intrinsics.width_px - 1) / 2.0,
                          (truth.intrinsics.height_px - 1) / 2.0);
  const Eigen::Vector3d a = truth.InShip().Unproject(c), b = calibrated.InShip().Unproject(c);
  return std::abs(std::atan2(b.x(), b.z()) - std::atan2(a.x(), a.z())) * 180.0 / M_PI;
}

}  // namespace lookout::testing
