#pragma once

#include "core/calib/calibration_result.h"
#include "core/calib/radial_distortion.h"

#include <optional>
#include <vector>

namespace lookout {

struct PointCalibrationOptions {
  int width_px = 0;  // image size (required)
  int height_px = 0;
  // Eq. (2-31) to (2-37) before the refinement; off: no lens distortion is estimated.
  bool estimate_distortion = true;
  // Non-linear refinement of the reprojection error over K, R, T (and k1, k2) after the DLT.
  bool refine = true;
  bool estimate_skew = false;  // β; off keeps β = 0 in the refinement
  double outlier_px = 1.5;     // residuals above this are flagged (and not used when > 0)
  int max_refine_iterations = 100;
  RadialDistortionOptions radial;
  void Check() const;
};

// A camera from surveyed points only (ch. 2.5): DLT, the iterative distortion estimate, then a
// Levenberg-Marquardt refinement of every parameter. The points' frame becomes the "ship" of
// the returned RigCamera.
CameraCalibration CalibrateCameraFromPoints(const std::vector<SurveyedPoint>& points,
                                            const PointCalibrationOptions& options);

struct PoseOptions {
  double outlier_px = 1.5;
  int max_iterations = 100;
  // Also refine αu, αv, u0, v0 on the surveyed points (distortion stays the board's). A board
  // held a few metres from a long lens leaves its focal length and centre uncertain by
  // several 1e-4, which is a tenth of a pixel of pointing at the image edge; points spread
  // over the view out to kilometres fix them. Used from `min_points_for_intrinsics` points.
  bool refine_intrinsics = true;
  int min_points_for_intrinsics = 12;
};

// Extrinsics only, with K and distortion known (from a board): PnP, refined by
// Levenberg-Marquardt. Needs 4 points; 6 non-coplanar recommended.
CameraCalibration CalibratePoseFromPoints(const std::vector<SurveyedPoint>& points,
                                          const Intrinsics& intrinsics,
                                          const Distortion& distortion,
                                          const PoseOptions& options = {});

// Residuals of every point through `camera` (placed in the points' frame).
std::vector<PointResidual> Reproject(const RigCamera& camera,
                                     const std::vector<SurveyedPoint>& points, double outlier_px);

}  // namespace lookout
