#pragma once

#include "core/calib/dlt.h"

#include <vector>

namespace lookout {

struct RadialDistortionOptions {
  int max_iterations = 5000;
  // Stop when k1 and k2 are within this of where the iteration is heading. The DLT absorbs
  // much of the distortion into αu, αv, so the iteration converges linearly and slowly (rate
  // ~0.97 per step for the dissertation's rig): the remaining error is estimated from the
  // change per step and its rate, not taken as the last change.
  double tolerance = 1e-6;
  DltOptions dlt;
};

struct RadialDistortionResult {
  DltResult dlt;          // the last calibration, on the corrected points
  Distortion distortion;  // kRadialCorrective k1, k2 (normalised coordinates, Eq. 2-34)
  int iterations = 0;
  bool converged = false;
  std::vector<double> rms_history_px;  // reprojection RMS of the raw points, per iteration
};

// Eq. (2-35) to (2-37) for one calibration: k1, k2 that move the observed points onto the
// projections of P, with r measured on the observed points (u0, v0, αu, αv from K).
Eigen::Vector2d EstimateRadialDistortion(const std::vector<SurveyedPoint>& observed,
                                         const DltResult& calibration);

// The dissertation's iteration (ch. 2.5.3): calibrate, estimate k1 and k2, correct the observed
// points, calibrate again, until k1 and k2 change by less than the tolerance.
RadialDistortionResult CalibrateWithRadialDistortion(const std::vector<SurveyedPoint>& points,
                                                     const RadialDistortionOptions& options = {});

}  // namespace lookout
