#pragma once

#include "core/geometry/rig.h"
#include "core/geometry/rotation.h"
#include "core/sim/chessboard.h"
#include "core/sim/scenario.h"

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// Hull markers of the simulator: the stable points on the own ship's hull of ch. 7.2.2, drawn
// as flat square boards with a 2x2 checker (the centre, where four squares meet, is the
// reference point). They are fixed in the ship frame, so the ship's roll and pitch do not move
// them in the image; each camera's vibration does.

// A board placed in the world for one capture (the own ship's attitude at that instant).
struct PlacedBoard {
  Eigen::Vector3d center_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_world = Eigen::Vector3d::UnitX();    // along its bottom edge: ship +X
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitY();       // along its side edge: ship +Y
  Eigen::Vector3d normal_world = -Eigen::Vector3d::UnitZ();  // out of its face: aft (ship -Z)
  double half_size_m = 0.75;
  double turn_rad = 0.0;  // of the checker on the board
  // A calibration chessboard in place of the 2x2 checker (simulated calibration sessions):
  // the board is then the chessboard's outline, and half_size_m and turn_rad are unused.
  std::optional<ChessboardPattern> chessboard;

  // Half the board's width and height (metres along right and up).
  Eigen::Vector2d HalfExtentM() const;
};

// Each marker's board in the world when the own ship has `attitude` (Eq. 2-18, 2-19).
std::vector<PlacedBoard> PlaceHullMarkers(const std::vector<HullMarkerSpec>& markers,
                                          const Attitude& attitude);

// Points around a board's outline in the world, `per_edge` on each edge starting at a corner:
// for its extent in an image, where lens distortion bows the edges of a large board.
std::vector<Eigen::Vector3d> BoardOutline(const PlacedBoard& board, int per_edge = 8);

// The point (x, y) metres from the board's centre along right and up, in the checker's own
// axes (turned by turn_rad).
Eigen::Vector2d CheckerCoordinates(const PlacedBoard& board, const Eigen::Vector2d& on_board_m);
// Albedo (linear RGB) of the checker at (x, y) in its own axes: the upper right and lower left
// squares are white.
Eigen::Vector3f CheckerAlbedo(const Eigen::Vector2d& checker_m);

// "hull_<name>_<side>.png", the name reduced to letters, digits, '-' and '_'.
std::string HullTemplateFileName(const std::string& marker_name, Side side);

// Half side (px) of a marker's template: the inner 60 % of the board as `camera` sees it, so
// that the lens blur of the board's outer edge, and the sea behind, stay outside it. The
// template is 2 h + 1 px square.
int HullTemplateHalfPx(const RigCamera& camera, const HullMarkerSpec& marker);

// Pixels of the template cut from a calibration image for a point calibrated at `pixel`:
// origin round(pixel) - h (the convention of HullPointTracker).
cv::Rect HullTemplateRect(const Eigen::Vector2d& pixel, int half_px);

// The markers as the rig's hull points: calibrated pixel from each camera of `rig` (no
// vibration, level ship), seen when the whole board lies 3 px inside the image, template
// file per camera. Throws lookout::Error naming the marker and camera when a board spans too
// few pixels to be found.
std::vector<HullPoint> HullPointsOfMarkers(const StereoRig& rig,
                                           const std::vector<HullMarkerSpec>& markers);

}  // namespace lookout
