#pragma once

#include "core/calib/board_calibration.h"
#include "core/calib/calibration_result.h"
#include "core/calib/rig_calibration.h"

#include <string>

#include <nlohmann/json.hpp>

namespace lookout::cli {

// What `lookout calibrate ...` prints: K, distortion, R (as φ), T, RMS and the worst points.
std::string CameraText(const std::string& title, const RigCamera& camera, bool has_pose);
nlohmann::json CameraJson(const RigCamera& camera, bool has_pose);
std::string ResidualsText(const std::vector<PointResidual>& residuals, int worst);
nlohmann::json ResidualsJson(const std::vector<PointResidual>& residuals);
std::string BoardViewsText(const BoardCalibration& calibration);
nlohmann::json BoardViewsJson(const BoardCalibration& calibration);
std::string RigReportText(const RigCalibrationReport& report);
nlohmann::json RigReportJson(const RigCalibrationReport& report);

}  // namespace lookout::cli
