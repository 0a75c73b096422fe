#pragma once

#include "core/calib/board_calibration.h"
#include "core/calib/calibration_result.h"
#include "core/geometry/rig.h"

#include <Eigen/Core>

namespace lookout {

// What a rig calibration implies for the measurement (ch. 4.1).
struct RigCalibrationReport {
  double baseline_m = 0.0;
  // Right camera relative to the left, angles of Eq. (7-2) in degrees (φx, φy, φz of
  // right_from_left); the relative yaw φy is what biases the disparity.
  Eigen::Vector3d relative_phi_deg = Eigen::Vector3d::Zero();
  // 1-σ of the relative yaw from the two calibrations' uncertainties.
  double sigma_relative_yaw_deg = 0.0;
  double sigma_disparity_px = 0.0;  // that yaw as a disparity (α_u · σ)
  double focal_px = 0.0;
  // Expected range error at 1 and 2 NM: from the calibration alone, from matching alone
  // (δ = matching_error_px, Eq. 4-7) and both (root sum of squares). Metres.
  struct AtRange {
    double range_m = 0.0;
    double calibration_m = 0.0;
    double matching_m = 0.0;
    double total_m = 0.0;
  };
  AtRange at_1nm, at_2nm;
  double matching_error_px = 0.1;
  // What RangeErrorAt needs besides the above.
  double sigma_baseline_m = 0.0;
  double hfov_deg = 0.0;
  int width_px = 0;
};

// The report's range errors at any range (1 and 2 NM are filled by ReportRig).
RigCalibrationReport::AtRange RangeErrorAt(const RigCalibrationReport& report, double range_m);

// Puts two calibrated cameras (same frame: the ship's) into a rig, with the report.
StereoRig ComposeRig(const CameraCalibration& left, const CameraCalibration& right,
                     const std::string& name = "rig");
// A rig from a stereo board calibration, which knows the cameras only relative to each other:
// the left camera is taken as level and looking ahead, the pair's midpoint height_m above the
// waterline. For a ship rig, calibrate each camera's pose from surveyed points instead.
StereoRig RigFromStereoBoard(const StereoBoardCalibration& stereo, double height_m,
                             const std::string& name = "rig");

RigCalibrationReport ReportRig(const CameraCalibration& left, const CameraCalibration& right,
                               double matching_error_px = 0.1);

}  // namespace lookout
