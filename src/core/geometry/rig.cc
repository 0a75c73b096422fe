#include "core/geometry/rig.h"

#include "core/util/check.h"

#include <Eigen/Dense>

namespace lookout {

const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

Eigen::Matrix3d RigCamera::CameraFromShip() const { return lookout::CameraFromShip(phi_deg); }

Camera RigCamera::InWorld(const Attitude& attitude) const {
  // Eq. (2-20): x_c = R (R_S X - T) with R_S = ship_from_world.
  const Eigen::Matrix3d ship_from_world = ShipFromWorld(attitude);
  return Camera(intrinsics, distortion, CameraFromShip() * ship_from_world,
                ship_from_world.transpose() * position_ship_m);
}

Camera RigCamera::InShip() const {
  return Camera(intrinsics, distortion, CameraFromShip(), position_ship_m);
}

double StereoRig::BaselineM() const {
  return (right.position_ship_m - left.position_ship_m).norm();
}

double StereoRig::HeightM() const {
  return 0.5 * (left.position_ship_m.y() + right.position_ship_m.y());
}

void StereoRig::Check() const {
  for (Side side : {Side::kLeft, Side::kRight}) {
    const RigCamera& cam = camera(side);
    try {
      cam.intrinsics.Check();
    } catch (const Error& e) {
      throw Error(std::string(SideName(side)) + " camera: " + e.what());
    }
    LOOKOUT_CHECK(cam.position_ship_m.allFinite() && cam.phi_deg.allFinite())
        << SideName(side) << " camera: position or rotation holds NaN";
  }
  LOOKOUT_CHECK(BaselineM() > 0.01)
      << "rig baseline is " << BaselineM() << " m: the two cameras sit at the same place";
}

StereoRig MakeStandardRig(double baseline_m, double height_m, const Intrinsics& intrinsics) {
  StereoRig rig;
  rig.left.intrinsics = rig.right.intrinsics = intrinsics;
  rig.left.position_ship_m = Eigen::Vector3d(-0.5 * baseline_m, height_m, 0.0);
  rig.right.position_ship_m = Eigen::Vector3d(0.5 * baseline_m, height_m, 0.0);
  rig.Check();
  return rig;
}

}  // namespace lookout
