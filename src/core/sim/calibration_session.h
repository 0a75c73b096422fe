#pragma once

#include "core/geometry/rig.h"
#include "core/sim/chessboard.h"
#include "core/sim/hull_markers.h"
#include "core/sim/scenario.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Simulated calibration sessions (issue 7): for each camera a chessboard held at varied poses
// close in front of it, and the harbour scene with surveyed landmark boards and the scenario's
// hull markers, each with its exact pixel from the camera model as the ground truth. The own
// ship lies still (level, no vibration), so world == ship.

struct CalibrationSessionSpec {
  ChessboardPattern board;  // 9x6 inner corners, 90 mm squares
  int views = 15;           // board images per camera
  // The board's width as a share of the image width, seen face on: its distance follows from
  // the lens (1.6 to 3.9 m for the dissertation's 43° camera), so a long lens gets the same
  // coverage of its image from farther away.
  double min_board_share = 0.35;
  double max_board_share = 0.85;
  double max_tilt_deg = 38.0;    // of the board about its horizontal and vertical axes
  double max_turn_deg = 15.0;    // of the board in its own plane
  double image_margin_px = 2.0;  // the whole board (margin included) this far inside the image

  int landmarks = 30;  // surveyed marker boards (2x2 checker, centre is the point)
  double min_landmark_range_m = 30.0;
  double max_landmark_range_m = 1500.0;
  double max_landmark_height_m = 40.0;   // of a board's centre above the sea
  double landmark_span_px = 24.0;        // side of each board in the image (sized by range)
  double max_single_camera_share = 0.2;  // of landmarks seen by one camera only

  unsigned seed = 1;
  double survey_noise_m = 0.0;  // s.d. per axis added to the written survey coordinates

  // Throws lookout::Error naming the bad field.
  void Check() const;
};

// One board image: the board's pose and the exact pixel of every inner corner.
struct BoardShot {
  std::string image_file;   // "left_00.png", relative to board/
  PlacedBoard board;        // in the world (== ship)
  double distance_m = 0.0;  // of the board's centre along the optical axis
  double tilt_x_deg = 0.0, tilt_y_deg = 0.0, turn_deg = 0.0;
  std::vector<Eigen::Vector2d> corners_px;  // index row * cols + col
};

// A surveyed point with a board on it: a landmark of the harbour or a hull marker.
struct SessionPoint {
  std::string name;
  bool hull_marker = false;
  Eigen::Vector3d position_ship_m = Eigen::Vector3d::Zero();  // the truth
  Eigen::Vector3d surveyed_m = Eigen::Vector3d::Zero();       // as written in survey.csv
  PlacedBoard board;
  std::array<bool, 2> seen{false, false};  // left, right: whole board inside the image
  std::array<Eigen::Vector2d, 2> pixel{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

// Everything a session shows and its ground truth; the geometry only, nothing rendered.
struct CalibrationSessionPlan {
  StereoRig rig;  // the scenario's true rig (misalignment and distortion included)
  std::array<std::vector<BoardShot>, 2> shots;  // left, right
  std::vector<SessionPoint> points;             // the landmarks, then the hull markers
};

// Poses the board for each camera and places the landmarks. Throws lookout::Error when the
// board cannot fit the image or the landmarks cannot be spread without overlapping.
CalibrationSessionPlan PlanCalibrationSession(const Scenario& scenario,
                                              const CalibrationSessionSpec& spec);

// What RenderCalibrationSession wrote.
struct CalibrationSessionSummary {
  std::array<int, 2> board_images{0, 0};
  int corners_per_image = 0;
  std::array<int, 2> landmarks_seen{0, 0};  // landmarks (not hull markers) per camera
  std::array<int, 2> hull_markers_seen{0, 0};
  int landmarks_seen_by_both = 0;
  double seconds = 0.0;
  std::vector<std::string> files;  // relative to the output folder
};

// Called after each image with (images done, images total).
using CalibrationProgress = std::function<void(int64_t, int64_t)>;

// Renders a planned session with the scenario's cameras (lens distortion, blur, sensor noise)
// and writes it into `out_dir` (created when missing):
//   rig_truth.yaml, session.yaml,
//   board/board.yaml, board/corners_truth.csv, board/left_NN.png, board/right_NN.png,
//   landmarks/left.png, landmarks/right.png, landmarks/points_left.csv,
//   landmarks/points_right.csv, landmarks/survey.csv.
// Throws lookout::Error naming the file that cannot be written.
CalibrationSessionSummary RenderCalibrationSession(const Scenario& scenario,
                                                   const CalibrationSessionSpec& spec,
                                                   const std::string& out_dir,
                                                   const CalibrationProgress& progress = {});

}  // namespace lookout
