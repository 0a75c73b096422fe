#include "core/calib/rig_calibration.h"

#include "core/geometry/error_model.h"
#include "core/geometry/rotation.h"
#include "core/util/units.h"

#include <cmath>

namespace lookout {

StereoRig ComposeRig(const CameraCalibration& left, const CameraCalibration& right,
                     const std::string& name) {
  StereoRig rig;
  rig.name = name;
  rig.left = left.camera;
  rig.right = right.camera;
  rig.Check();
  return rig;
}

StereoRig RigFromStereoBoard(const StereoBoardCalibration& stereo, double height_m,
                             const std::string& name) {
  StereoRig rig;
  rig.name = name;
  rig.left.intrinsics = stereo.left.intrinsics;
  rig.left.distortion = stereo.left.distortion;
  rig.right.intrinsics = stereo.right.intrinsics;
  rig.right.distortion = stereo.right.distortion;
  // x_right = R x_left + T: the right centre is -Rᵀ T in the left camera's frame, which for a
  // level left camera is the ship frame with Y flipped.
  const Eigen::Vector3d right_in_left =
      -stereo.right_from_left.transpose() * stereo.left_in_right_m;
  const Eigen::Vector3d offset_ship = kYFlip * right_in_left;
  rig.left.position_ship_m = Eigen::Vector3d(0, height_m, 0) - offset_ship / 2;
  rig.right.position_ship_m = Eigen::Vector3d(0, height_m, 0) + offset_ship / 2;
  rig.right.phi_deg = PhiFromCameraFromShip(stereo.right_from_left * rig.left.CameraFromShip());
  rig.Check();
  return rig;
}

RigCalibrationReport ReportRig(const CameraCalibration& left, const CameraCalibration& right,
                               double matching_error_px) {
  RigCalibrationReport report;
  const StereoRig rig = ComposeRig(left, right);
  report.baseline_m = rig.BaselineM();
  // right_from_left between the camera frames, as angles of Eq. (7-2).
  const Eigen::Matrix3d right_from_left =
      rig.right.CameraFromShip() * rig.left.CameraFromShip().transpose();
  report.relative_phi_deg = PhiFromCameraFromShip(right_from_left * kYFlip);
  report.sigma_relative_yaw_deg =
      std::hypot(left.sigma_center_bearing_deg, right.sigma_center_bearing_deg);
  report.focal_px = 0.5 * (rig.left.intrinsics.alpha_u + rig.right.intrinsics.alpha_u);
  report.sigma_disparity_px = report.focal_px * DegToRad(report.sigma_relative_yaw_deg);
  report.matching_error_px = matching_error_px;
  // The baseline's own uncertainty scales every range by ΔB/B.
  report.sigma_baseline_m = std::hypot(left.sigma_position_m.x(), right.sigma_position_m.x());
  report.hfov_deg = rig.left.intrinsics.HfovDeg();
  report.width_px = rig.left.intrinsics.width_px;
  report.at_1nm = RangeErrorAt(report, kNauticalMileM);
  report.at_2nm = RangeErrorAt(report, 2 * kNauticalMileM);
  return report;
}

RigCalibrationReport::AtRange RangeErrorAt(const RigCalibrationReport& report, double range_m) {
  RigCalibrationReport::AtRange a;
  a.range_m = range_m;
  if (!(range_m > 0) || !(report.baseline_m > 0)) return a;
  StereoErrorModel model;
  model.baseline_m = report.baseline_m;
  model.hfov_deg = report.hfov_deg;
  model.width_px = report.width_px;
  // The relative yaw's σ acts as a matching error common to every point (Eq. 4-7).
  StereoErrorModel from_calibration = model;
  from_calibration.match_error_px = std::max(report.sigma_disparity_px, 1e-12);
  model.match_error_px = report.matching_error_px;
  a.calibration_m = std::hypot(from_calibration.RangeErrorM(range_m),
                               range_m * report.sigma_baseline_m / report.baseline_m);
  a.matching_m = model.RangeErrorM(range_m);
  a.total_m = std::hypot(a.calibration_m, a.matching_m);
  return a;
}

}  // namespace lookout
