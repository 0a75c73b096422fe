#pragma once

#include "core/calib/calibration_result.h"

#include <string>

namespace lookout {

// One camera's calibration (YAML): what `lookout calibrate board` and `calibrate points` write
// and `calibrate rig` reads. The camera is the rig file's camera block (position and φ present
// once the extrinsics are known), plus how it was calibrated.
struct CameraFile {
  RigCamera camera;
  bool has_pose = false;  // position_ship_m and phi_deg were calibrated
  std::string method;     // "board", "points", ...
  double rms_px = 0.0;
  int observations = 0;  // views or points used
  Eigen::Vector3d sigma_phi_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_position_m = Eigen::Vector3d::Zero();
  double sigma_center_bearing_deg = 0.0;
};

CameraFile LoadCameraFile(const std::string& path);
CameraFile ParseCameraFile(const std::string& yaml_text, const std::string& path);
void SaveCameraFile(const CameraFile& file, const std::string& path);
CameraFile CameraFileFrom(const CameraCalibration& calibration);
CameraCalibration CalibrationFrom(const CameraFile& file);  // residuals left empty

}  // namespace lookout
