#include "core/sim/hull_markers.h"

#include "core/util/check.h"

#include <cctype>
#include <cmath>

#include <Eigen/Dense>

namespace lookout {

std::vector<PlacedBoard> PlaceHullMarkers(const std::vector<HullMarkerSpec>& markers,
                                          const Attitude& attitude) {
  const Eigen::Matrix3d world_from_ship = WorldFromShip(attitude);
  std::vector<PlacedBoard> boards;
  for (const HullMarkerSpec& m : markers) {
    PlacedBoard b;
    // The ship frame's origin is the world's (the waterline below the rig centre).
    b.center_world = world_from_ship * m.position_ship_m;
    b.right_world = world_from_ship.col(0);
    b.up_world = world_from_ship.col(1);
    b.normal_world = -world_from_ship.col(2);
    b.half_size_m = 0.5 * m.size_m;
    b.turn_rad = DegToRad(m.turn_deg);
    boards.push_back(b);
  }
  return boards;
}

Eigen::Vector2d PlacedBoard::HalfExtentM() const {
  return chessboard ? chessboard->HalfExtentM() : Eigen::Vector2d(half_size_m, half_size_m);
}

std::vector<Eigen::Vector3d> BoardOutline(const PlacedBoard& board, int per_edge) {
  const Eigen::Vector2d h = board.HalfExtentM();
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 4 * per_edge; ++k) {
    const double t = 2.0 * (k % per_edge) / per_edge - 1.0;  // along the edge, -1 .. 1
    const int edge = k / per_edge;
    const Eigen::Vector2d p = edge == 0   ? Eigen::Vector2d(t * h.x(), -h.y())
                              : edge == 1 ? Eigen::Vector2d(h.x(), t * h.y())
                              : edge == 2 ? Eigen::Vector2d(-t * h.x(), h.y())
                                          : Eigen::Vector2d(-h.x(), -t * h.y());
    points.push_back(board.center_world + p.x() * board.right_world + p.y() * board.up_world);
  }
  return points;
}

Eigen::Vector2d CheckerCoordinates(const PlacedBoard& board, const Eigen::Vector2d& p) {
  const double c = std::cos(board.turn_rad), s = std::sin(board.turn_rad);
  return Eigen::Vector2d(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
}

Eigen::Vector3f CheckerAlbedo(const Eigen::Vector2d& q) {
  const bool white = (q.x() > 0.0) == (q.y() > 0.0);
  return white ? Eigen::Vector3f(0.9f, 0.9f, 0.88f) : Eigen::Vector3f(0.03f, 0.03f, 0.035f);
}

std::string HullTemplateFileName(const std::string& marker_name, Side side) {
  std::string name;
  for (char c : marker_name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    name += keep ? c : '_';
  }
  return "hull_" + name + "_" + SideName(side) + ".png";
}

namespace {

// Board side in pixels seen by `camera` (ship frame), from its depth along the optical axis.
double BoardPx(const RigCamera& camera, const HullMarkerSpec& marker) {
  const Eigen::Vector3d in_camera =
      camera.CameraFromShip() * (marker.position_ship_m - camera.position_ship_m);
  if (in_camera.z() <= 0.0) return 0.0;
  return camera.intrinsics.alpha_u * marker.size_m / in_camera.z();
}

}  // namespace

int HullTemplateHalfPx(const RigCamera& camera, const HullMarkerSpec& marker) {
  return static_cast<int>(std::floor(0.3 * BoardPx(camera, marker)));
}

cv::Rect HullTemplateRect(const Eigen::Vector2d& pixel, int half_px) {
  const int x0 = static_cast<int>(std::lround(pixel.x())) - half_px;
  const int y0 = static_cast<int>(std::lround(pixel.y())) - half_px;
  return cv::Rect(x0, y0, 2 * half_px + 1, 2 * half_px + 1);
}

std::vector<HullPoint> HullPointsOfMarkers(const StereoRig& rig,
                                           const std::vector<HullMarkerSpec>& markers) {
  std::vector<HullPoint> points;
  for (const HullMarkerSpec& m : markers) {
    HullPoint point;
    point.name = m.name;
    point.position_ship_m = m.position_ship_m;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const RigCamera& cam = rig.camera(side);
      HullPoint::View& view = side == Side::kLeft ? point.left : point.right;
      const std::optional<Eigen::Vector2d> px = cam.InShip().Project(m.position_ship_m);
      if (!px) continue;
      const double half_board = 0.5 * BoardPx(cam, m) + 3.0;
      const Intrinsics& in = cam.intrinsics;
      if (px->x() - half_board < 0.0 || px->y() - half_board < 0.0 ||
          px->x() + half_board > in.width_px - 1.0 || px->y() + half_board > in.height_px - 1.0) {
        continue;
      }
      LOOKOUT_CHECK(HullTemplateHalfPx(cam, m) >= 4)
          << "hull marker '" << m.name << "' spans only " << BoardPx(cam, m) << " px in the "
          << SideName(side) << " camera (at least 15 px are needed): make size_m larger or"
          << " bring it closer";
      view.seen = true;
      view.pixel = *px;
      view.template_file = HullTemplateFileName(m.name, side);
    }
    points.push_back(point);
  }
  return points;
}

}  // namespace lookout
