#pragma once

#include "core/calib/board.h"
#include "core/geometry/camera.h"

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

struct BoardCalibrationOptions {
  // Views whose RMS exceeds max(reject_view_px, reject_view_factor x the overall RMS) are
  // rejected and the camera calibrated again without them.
  double reject_view_px = 1.0;
  double reject_view_factor = 3.0;
  int min_views = 3;
  bool estimate_k3 = false;
  bool estimate_tangential = true;
  void Check() const;
};

// Intrinsics of one camera from board views (Zhang's method, cv::calibrateCamera).
struct BoardCalibration {
  Intrinsics intrinsics;
  Distortion distortion;         // kOpenCV
  double rms_px = 0.0;           // over the views kept
  std::vector<BoardView> views;  // every view given, with its RMS and rejection
  int views_used = 0;
};

BoardCalibration CalibrateBoard(std::vector<BoardView> views, const BoardSpec& board,
                                cv::Size image_size, const BoardCalibrationOptions& options = {});

// Both cameras from views of the board seen by both at once (cv::stereoCalibrate, intrinsics
// from each camera's own calibration first).
struct StereoBoardCalibration {
  BoardCalibration left, right;
  Eigen::Matrix3d right_from_left = Eigen::Matrix3d::Identity();  // rotation, camera frames
  Eigen::Vector3d left_in_right_m = Eigen::Vector3d::Zero();      // translation of stereoCalibrate
  double baseline_m = 0.0;
  double rms_px = 0.0;  // stereoCalibrate's, both cameras
  int pairs_used = 0;
};

StereoBoardCalibration CalibrateStereoBoard(const std::vector<BoardView>& left,
                                            const std::vector<BoardView>& right,
                                            const BoardSpec& board, cv::Size image_size,
                                            const BoardCalibrationOptions& options = {});

}  // namespace lookout
