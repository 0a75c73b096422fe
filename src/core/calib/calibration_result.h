#pragma once

#include "core/geometry/rig.h"

#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// One point's fit after calibration.
struct PointResidual {
  std::string name;
  Eigen::Vector2d observed_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d reprojected_px = Eigen::Vector2d::Zero();
  double error_px = 0.0;
  bool outlier = false;  // error above the options' outlier bound
};

// Summary figures of a set of residuals.
double RmsError(const std::vector<PointResidual>& residuals);
// Indices of the `count` largest errors, largest first.
std::vector<int> WorstResiduals(const std::vector<PointResidual>& residuals, int count);

// A camera calibrated from points, with how well it is determined.
struct CameraCalibration {
  RigCamera camera;  // intrinsics, distortion, pose in the points' frame (position_ship_m, φ)
  std::vector<PointResidual> residuals;
  double rms_px = 0.0;
  int outliers = 0;
  // 1-σ uncertainty from the fit's covariance (σ² (JᵀJ)⁻¹, σ from the residuals).
  Eigen::Vector3d sigma_phi_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d sigma_k12 = Eigen::Vector2d::Zero();  // radial k1, k2 when estimated
  // 1-σ of the horizontal direction of the ray through the image centre: what the range of a
  // distant target depends on (ch. 4.1).
  double sigma_center_bearing_deg = 0.0;
  std::string method;  // "dlt", "dlt+distortion", "refined", "pnp"
  int iterations = 0;  // distortion iterations (Eq. 2-37) or solver iterations
};

}  // namespace lookout
