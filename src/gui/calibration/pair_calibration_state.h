#pragma once

#include "core/calib/board.h"
#include "core/calib/board_calibration.h"
#include "core/calib/calibration_result.h"
#include "core/calib/surveyed_points.h"
#include "core/geometry/rig.h"

#include <array>
#include <optional>
#include <vector>

#include <QString>
#include <opencv2/core.hpp>

namespace lookout::gui {

// What the source page collected: where each camera's board images and landmark image come
// from, and the board.
struct PairCalibrationInputs {
  enum class Kind { kImageFolders, kRecording };
  Kind kind = Kind::kImageFolders;
  // Image folders: board images per camera (a folder may hold both, named left*/right*), and
  // the image the surveyed points are clicked in.
  std::array<QString, 2> board_folders;
  std::array<QString, 2> landmark_images;
  // Recording: board views every frame_step frames from first_frame (at most max_views),
  // landmarks clicked in frame landmark_frame.
  QString recording_dir;
  int first_frame = 0;
  int frame_step = 10;
  int max_views = 30;
  int landmark_frame = 0;
  // Without a board each camera is calibrated from its surveyed points alone (ch. 2.5).
  bool use_board = true;
  BoardSpec board;
};

// One camera's progress through the wizard.
struct PairCameraState {
  std::optional<BoardCalibration> board;         // intrinsics page
  std::optional<CameraCalibration> calibration;  // surveyed points page: pose (and K)
};

// Shared by the camera pair wizard's pages; lives in the wizard, GUI thread only.
struct PairCalibrationState {
  PairCalibrationInputs inputs;
  int generation = 0;  // bumped when the inputs change: pages then start over
  std::array<PairCameraState, 2> cameras;
  // The survey (names and positions, no pixels) loaded on one camera's points page, offered
  // to the other camera's.
  std::vector<SurveyedPoint> survey;
  PairCameraState& camera(Side side) { return cameras[static_cast<int>(side)]; }
};

}  // namespace lookout::gui
