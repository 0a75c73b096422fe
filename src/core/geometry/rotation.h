#pragma once

#include <Eigen/Core>

namespace lookout {

// Frames (docs/ARCHITECTURE.md, "Frames"). World: level, heading-fixed, origin at the sea surface
// below the middle of the rig; X to starboard, Y up, Z ahead (ch. 7). Ship: fixed to the hull,
// same axes, equal to world when the ship lies still. Camera: x right, y down, z along the
// optical axis (Eq. 2-6). The dissertation writes its rotations for a frame whose Y points down
// like the camera's; kYFlip converts between that frame and ours, so its equations apply as
// printed.
inline const Eigen::Matrix3d kYFlip = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();

// Elementary rotations of Eq. (2-9), as printed (they map coordinates into the rotated frame).
Eigen::Matrix3d RotX(double theta_rad);
Eigen::Matrix3d RotY(double theta_rad);
Eigen::Matrix3d RotZ(double theta_rad);
// R = Rx Ry Rz, Eq. (2-9) and (7-2).
Eigen::Matrix3d RotXYZ(double x_rad, double y_rad, double z_rad);

// Own ship's attitude in the dissertation's angles: roll θZ (positive: starboard side down) and
// pitch θX (positive: bow up).
struct Attitude {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
};

// Eq. (2-18), (2-19): ship coordinates from world coordinates, R_S = Rz(θZ) Rx(θX).
Eigen::Matrix3d ShipFromWorld(const Attitude& attitude);
Eigen::Matrix3d WorldFromShip(const Attitude& attitude);

// Camera coordinates from ship coordinates for a camera turned by φx, φy, φz relative to the
// ship (Eq. 7-2, R = Rx(φx) Ry(φy) Rz(φz)). All zero: the camera looks straight ahead, level.
Eigen::Matrix3d CameraFromShip(const Eigen::Vector3d& phi_deg);

// Inverse of CameraFromShip for a proper rotation: the angles φx, φy, φz in degrees.
Eigen::Vector3d PhiFromCameraFromShip(const Eigen::Matrix3d& camera_from_ship);

double DegToRad(double deg);
double RadToDeg(double rad);

}  // namespace lookout
