#pragma once

#include "core/calib/calibration_result.h"
#include "core/calib/surveyed_points.h"

#include <vector>

namespace lookout {

// Which parameters of a RigCamera the refinement may change.
struct RefineMask {
  bool pose = true;        // φx, φy, φz and the position
  bool intrinsics = true;  // αu, αv, u0, v0
  bool skew = false;       // β
  bool radial = false;     // k1, k2
};

struct RefineOptions {
  RefineMask mask;
  int max_iterations = 100;
  double tolerance = 1e-10;  // relative change of the squared error that ends the iteration
};

// Levenberg-Marquardt on the reprojection error of every point through `initial` (distortion
// included), with the covariance σ² (JᵀJ)⁻¹ behind the result's σ figures. The residuals of
// the returned calibration are filled without outlier flags.
CameraCalibration RefineCamera(const std::vector<SurveyedPoint>& points, const RigCamera& initial,
                               const RefineOptions& options);

}  // namespace lookout
