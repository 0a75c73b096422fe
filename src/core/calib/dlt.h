#pragma once

#include "core/calib/calibration_result.h"
#include "core/calib/surveyed_points.h"
#include "core/geometry/camera.h"

#include <vector>

#include <Eigen/Core>

namespace lookout {

struct DltOptions {
  // Hartley's normalisation (centroid to the origin, mean distance √2 in the image and √3 in
  // space) before solving; off gives the dissertation's unconditioned system of Eq. (2-17).
  bool normalize = true;
};

struct DltResult {
  Eigen::Matrix<double, 3, 4> projection = Eigen::Matrix<double, 3, 4>::Zero();  // p34 = 1
  ProjectionParts parts;  // K, R, T of Eq. (2-23) to (2-30)
  std::vector<PointResidual> residuals;
  double rms_px = 0.0;
  double condition = 0.0;  // ratio of the largest to the smallest non-zero singular value
};

// Eq. (2-15) to (2-17): the 11 parameters of P from n >= 6 non-coplanar points by linear least
// squares, then Eq. (2-23) to (2-30) for K, R, T. `rotation_determinant` as for
// DecomposeProjection (-1 for the ship and world frames). Throws lookout::Error for a
// degenerate point set (CheckPointSet).
DltResult SolveDlt(const std::vector<SurveyedPoint>& points, const DltOptions& options = {},
                   double rotation_determinant = -1.0);

}  // namespace lookout
