#include "core/geometry/rotation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace lookout {

double DegToRad(double deg) { return deg * M_PI / 180.0; }
double RadToDeg(double rad) { return rad * 180.0 / M_PI; }

Eigen::Matrix3d RotX(double t) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(t), std::sin(t), 0, -std::sin(t), std::cos(t);
  return r;
}

Eigen::Matrix3d RotY(double t) {
  Eigen::Matrix3d r;
  r << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t);
  return r;
}

Eigen::Matrix3d RotZ(double t) {
  Eigen::Matrix3d r;
  r << std::cos(t), std::sin(t), 0, -std::sin(t), std::cos(t), 0, 0, 0, 1;
  return r;
}

Eigen::Matrix3d RotXYZ(double x, double y, double z) { return RotX(x) * RotY(y) * RotZ(z); }

Eigen::Matrix3d ShipFromWorld(const Attitude& a) {
  // Eq. (2-19) in the dissertation's Y-down frame, conjugated into ours.
  const Eigen::Matrix3d rs = RotZ(DegToRad(a.roll_deg)) * RotX(DegToRad(a.pitch_deg));
  return kYFlip * rs * kYFlip;
}

Eigen::Matrix3d WorldFromShip(const Attitude& a) { return ShipFromWorld(a).transpose(); }

Eigen::Matrix3d CameraFromShip(const Eigen::Vector3d& phi_deg) {
  // The camera frame is the dissertation's Y-down frame turned by Eq. (7-2).
  return RotXYZ(DegToRad(phi_deg.x()), DegToRad(phi_deg.y()), DegToRad(phi_deg.z())) * kYFlip;
}

Eigen::Vector3d PhiFromCameraFromShip(const Eigen::Matrix3d& camera_from_ship) {
  // R = Rx Ry Rz with the printed (transposed) elementary matrices: R(0,2) = -sin(y)... solve.
  const Eigen::Matrix3d r = camera_from_ship * kYFlip;
  // Rx(x) Ry(y) Rz(z): r(0,2) = sin y, r(1,2) = sin x cos y, r(2,2) = cos x cos y,
  // r(0,0) = cos y cos z, r(0,1) = cos y sin z.
  const double y = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double x = std::atan2(r(1, 2), r(2, 2));
  const double z = std::atan2(r(0, 1), r(0, 0));
  return Eigen::Vector3d(RadToDeg(x), RadToDeg(y), RadToDeg(z));
}

}  // namespace lookout
