#pragma once

#include <optional>

#include <Eigen/Core>

namespace lookout {

// The sea is the Earth's sphere; the world frame's origin lies on its surface, so its centre is
// at (0, -R, 0). No atmospheric refraction is modelled.
inline constexpr double kEarthRadiusM = 6371000.0;

Eigen::Vector3d EarthCenterWorld();

// Angle of the visible horizon below the horizontal for an eye h metres above the sea.
double HorizonDipRad(double height_m);
// Distance along the surface to the visible horizon, sqrt(2 R h) to first order.
double HorizonDistanceM(double height_m);
// Height of an object at surface distance d that lies hidden below the horizon for an eye at h.
double HiddenHeightM(double height_m, double distance_m);

// Nearest intersection of the ray origin + t dir (dir unit, t > 0) with the sea sphere.
std::optional<double> IntersectSea(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

// The point on the sea surface below (x, z): its world Y is -R + sqrt(R^2 - x^2 - z^2).
Eigen::Vector3d SeaSurfacePoint(double x_m, double z_m);
// Local vertical (unit) at a world point.
Eigen::Vector3d LocalUp(const Eigen::Vector3d& point_world);

}  // namespace lookout
