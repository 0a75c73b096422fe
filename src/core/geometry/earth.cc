#include "core/geometry/earth.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {

Eigen::Vector3d EarthCenterWorld() { return Eigen::Vector3d(0.0, -kEarthRadiusM, 0.0); }

double HorizonDipRad(double height_m) {
  return std::acos(kEarthRadiusM / (kEarthRadiusM + std::max(0.0, height_m)));
}

double HorizonDistanceM(double height_m) { return kEarthRadiusM * HorizonDipRad(height_m); }

double HiddenHeightM(double height_m, double distance_m) {
  const double beyond = distance_m - HorizonDistanceM(height_m);
  if (beyond <= 0.0) return 0.0;
  // Height above the sphere of the tangent ray at arc length `beyond` past the tangent point.
  return kEarthRadiusM / std::cos(beyond / kEarthRadiusM) - kEarthRadiusM;
}

std::optional<double> IntersectSea(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d oc = origin - EarthCenterWorld();
  const double b = oc.dot(dir);
  // c = |oc|^2 - R^2 computed as (|oc| - R)(|oc| + R) to keep precision near the surface.
  const double oc_norm = oc.norm();
  const double c = (oc_norm - kEarthRadiusM) * (oc_norm + kEarthRadiusM);
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  // Only eyes above the sea looking down at it see it; the nearer root -b - sqrt(disc) is
  // written as c / (-b + sqrt(disc)) to avoid cancellation at grazing angles.
  if (c <= 0.0 || b >= 0.0) return std::nullopt;
  return c / (-b + std::sqrt(disc));
}

Eigen::Vector3d SeaSurfacePoint(double x_m, double z_m) {
  const double d2 = x_m * x_m + z_m * z_m;
  // -R + sqrt(R^2 - d2), written to avoid cancellation.
  const double y = -d2 / (kEarthRadiusM + std::sqrt(kEarthRadiusM * kEarthRadiusM - d2));
  return Eigen::Vector3d(x_m, y, z_m);
}

Eigen::Vector3d LocalUp(const Eigen::Vector3d& point_world) {
  return (point_world - EarthCenterWorld()).normalized();
}

}  // namespace lookout
