#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rotation.h"

#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

enum class Side { kLeft = 0, kRight = 1 };
const char* SideName(Side side);  // "left" / "right"

// One camera of the rig as mounted on the ship.
struct RigCamera {
  Intrinsics intrinsics;
  Distortion distortion;
  Eigen::Vector3d position_ship_m = Eigen::Vector3d::Zero();  // optical centre, ship frame
  Eigen::Vector3d phi_deg = Eigen::Vector3d::Zero();          // φx, φy, φz to the ship (Eq. 7-2)

  Eigen::Matrix3d CameraFromShip() const;
  // The camera placed in the world for a given own-ship attitude (Eq. 2-20).
  Camera InWorld(const Attitude& attitude) const;
  // The camera placed in the ship frame.
  Camera InShip() const;
};

// A stable point on the own ship's hull seen by one or both cameras (ch. 7.2.2).
struct HullPoint {
  std::string name;
  Eigen::Vector3d position_ship_m = Eigen::Vector3d::Zero();
  struct View {
    bool seen = false;                                // visible from this camera
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // where it was calibrated
    // Image patch, relative to the rig file's folder, cut from a calibration image with its
    // pixel (0, 0) at round(pixel - (size - 1) / 2) (core/horizon/hull_points.h).
    std::string template_file;
  };
  View left, right;
};

// The stereo pair: left at -B/2 and right at +B/2 on the ship's X axis (Fig. 7-2), at the
// height of the ship frame's origin above the sea given by the camera positions' Y.
struct StereoRig {
  std::string name = "rig";
  RigCamera left, right;
  std::vector<HullPoint> hull_points;

  const RigCamera& camera(Side side) const { return side == Side::kLeft ? left : right; }
  RigCamera& camera(Side side) { return side == Side::kLeft ? left : right; }
  double BaselineM() const;
  // Mean camera height above the sea surface (the ship frame's origin is on the waterline).
  double HeightM() const;
  // Throws lookout::Error naming the camera and field when something is unusable.
  void Check() const;
};

// Two identical level cameras looking ahead, B apart, h above the sea.
StereoRig MakeStandardRig(double baseline_m, double height_m, const Intrinsics& intrinsics);

}  // namespace lookout
