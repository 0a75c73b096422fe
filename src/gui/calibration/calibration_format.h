#pragma once

#include "core/calib/calibration_result.h"
#include "core/geometry/camera.h"

#include <QString>

namespace lookout::gui {

// Text of calibration figures for the wizards' result panels (rich text, short lines).
QString IntrinsicsHtml(const Intrinsics& intrinsics, const Distortion& distortion);
// φ, position and the fit of a camera calibrated from points.
QString PoseHtml(const CameraCalibration& calibration);
QString DistortionText(const Distortion& distortion);

}  // namespace lookout::gui
