#pragma once

#include "core/geometry/rig.h"

#include <vector>

#include <Eigen/Core>

namespace lookout {

// A camera's rotation to the ship from known hull points (ch. 7.2.2): with K, the lens and the
// centre T fixed, φx, φy, φz of Eq. (7-2) minimise the reprojection error of Eq. (7-1) over
// the points (Gauss-Newton from the camera's own φ, numerical Jacobian).
struct RotationFit {
  bool ok = false;  // converged with a well-conditioned system
  Eigen::Vector3d phi_deg = Eigen::Vector3d::Zero();
  std::vector<double> residual_px;          // per point, |projected - observed|
  double rms_px = 0.0;                      // sqrt(mean of squared residuals)
  double min_sensitivity_px_per_deg = 0.0;  // sqrt of the smallest eigenvalue of J^T J
};

// `ship_m[i]` seen at `pixels[i]` (original image, lens distortion in). At least two points.
RotationFit FitCameraRotation(const RigCamera& camera, const std::vector<Eigen::Vector3d>& ship_m,
                              const std::vector<Eigen::Vector2d>& pixels, int max_iterations = 20);

// Residuals of the points for `camera` as it is (its φ); a point behind it gets infinity.
std::vector<double> ReprojectionResiduals(const RigCamera& camera,
                                          const std::vector<Eigen::Vector3d>& ship_m,
                                          const std::vector<Eigen::Vector2d>& pixels);

// sqrt of the smallest eigenvalue of J^T J at the camera's φ (px per degree): how well the
// points fix all three angles; near 0 when they are too close together.
double RotationSensitivity(const RigCamera& camera, const std::vector<Eigen::Vector3d>& ship_m);

}  // namespace lookout
