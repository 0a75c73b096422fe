// The geometry of a simulated calibration session: board poses and landmark places, with
// their exact pixels (calibration_session.h).
#include "core/sim/calibration_session.h"
#include "core/sim/scene.h"
#include "core/util/check.h"
#include "core/util/random_draws.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

namespace lookout {

void CalibrationSessionSpec::Check() const {
  board.Check();
  LOOKOUT_CHECK(views >= 1 && views <= 200) << "views must be in [1, 200], got " << views;
  LOOKOUT_CHECK(min_board_share > 0.05 && min_board_share <= max_board_share &&
                max_board_share <= 1.0)
      << "min_board_share, max_board_share must satisfy 0.05 < min <= max <= 1, got "
      << min_board_share << ", " << max_board_share;
  LOOKOUT_CHECK(max_tilt_deg >= 0.0 && max_tilt_deg <= 60.0)
      << "max_tilt_deg must be in [0, 60], got " << max_tilt_deg;
  LOOKOUT_CHECK(max_turn_deg >= 0.0 && max_turn_deg <= 45.0)
      << "max_turn_deg must be in [0, 45], got " << max_turn_deg;
  LOOKOUT_CHECK(image_margin_px >= 0.0 && image_margin_px <= 50.0)
      << "image_margin_px must be in [0, 50], got " << image_margin_px;
  LOOKOUT_CHECK(landmarks >= 0 && landmarks <= 200)
      << "landmarks must be in [0, 200], got " << landmarks;
  LOOKOUT_CHECK(min_landmark_range_m >= 5.0 && min_landmark_range_m <= max_landmark_range_m &&
                max_landmark_range_m <= 20000.0)
      << "min_landmark_range_m, max_landmark_range_m must satisfy 5 <= min <= max <= 20000, got "
      << min_landmark_range_m << ", " << max_landmark_range_m;
  LOOKOUT_CHECK(max_landmark_height_m >= 1.0 && max_landmark_height_m <= 500.0)
      << "max_landmark_height_m must be in [1, 500], got " << max_landmark_height_m;
  LOOKOUT_CHECK(landmark_span_px >= 12.0 && landmark_span_px <= 200.0)
      << "landmark_span_px must be in [12, 200] (cornerSubPix needs room), got "
      << landmark_span_px;
  LOOKOUT_CHECK(max_single_camera_share >= 0.0 && max_single_camera_share <= 1.0)
      << "max_single_camera_share must be in [0, 1], got " << max_single_camera_share;
  LOOKOUT_CHECK(survey_noise_m >= 0.0 && survey_noise_m <= 10.0)
      << "survey_noise_m must be in [0, 10], got " << survey_noise_m;
}

namespace {

// A board's extent in one image, pixel-centre coordinates.
struct PixelBox {
  bool in_front = true;  // no part of it behind the camera
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;

  // Inside the image (which spans [-0.5, size - 0.5]) by `margin` pixels.
  bool Inside(const Intrinsics& in, double margin) const {
    return in_front && u0 >= margin - 0.5 && v0 >= margin - 0.5 &&
           u1 <= in.width_px - 0.5 - margin && v1 <= in.height_px - 0.5 - margin;
  }
  // Closer than `gap` pixels to another box.
  bool Near(const PixelBox& o, double gap) const {
    return in_front && o.in_front && u0 < o.u1 + gap && o.u0 < u1 + gap && v0 < o.v1 + gap &&
           o.v0 < v1 + gap;
  }
};

PixelBox OutlineBox(const PlacedBoard& board, const Camera& camera) {
  PixelBox box;
  for (const Eigen::Vector3d& point : BoardOutline(board)) {
    const std::optional<Eigen::Vector2d> px = camera.Project(point);
    if (!px) return PixelBox{false};
    box.u0 = std::min(box.u0, px->x());
    box.v0 = std::min(box.v0, px->y());
    box.u1 = std::max(box.u1, px->x());
    box.v1 = std::max(box.v1, px->y());
  }
  return box;
}

// Where the board's box goes in the image, as shares of the room left around it: the first
// nine views take the corners, the middles of the edges and the centre, the next four the
// corners again at other poses (the corners' coverage matters most for the lens distortion,
// and a board cannot put many corners there), the rest anywhere.
Eigen::Vector2d BoxPlace(int view, double random_u, double random_v) {
  if (view < 9) return {0.5 * (view % 3), 0.5 * (view / 3)};
  if (view < 13) return {static_cast<double>(view % 2), static_cast<double>((view - 9) / 2)};
  return {random_u, random_v};
}

BoardShot PoseBoard(const Camera& camera, const CalibrationSessionSpec& spec, Side side, int view) {
  const Intrinsics& in = camera.intrinsics();
  const unsigned s = static_cast<unsigned>(side);
  const auto uniform = [&](unsigned k) {
    return HashUniform(spec.seed, 200u + s, static_cast<unsigned>(view), k);
  };
  BoardShot shot;
  shot.image_file =
      std::string(SideName(side)) + "_" + (view < 10 ? "0" : "") + std::to_string(view) + ".png";
  const double width_m = 2.0 * spec.board.HalfExtentM().x();
  const double share =
      spec.min_board_share + (spec.max_board_share - spec.min_board_share) * uniform(0);
  double depth_m = in.alpha_u * width_m / (share * in.width_px);
  shot.tilt_x_deg = spec.max_tilt_deg * (2.0 * uniform(1) - 1.0);
  shot.tilt_y_deg = spec.max_tilt_deg * (2.0 * uniform(2) - 1.0);
  shot.turn_deg = spec.max_turn_deg * (2.0 * uniform(3) - 1.0);
  const Eigen::Vector2d place = BoxPlace(view, uniform(4), uniform(5));

  // The board's axes in the camera: face on (right = x, up = -y, its face toward the camera)
  // turned by the tilts and the turn.
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(DegToRad(shot.turn_deg), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(DegToRad(shot.tilt_x_deg), Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(DegToRad(shot.tilt_y_deg), Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = camera.camera_from_world().transpose();
  PlacedBoard& b = shot.board;
  b.chessboard = spec.board;
  b.right_world = world_from_camera * turn * Eigen::Vector3d::UnitX();
  b.up_world = world_from_camera * turn * -Eigen::Vector3d::UnitY();
  b.normal_world = world_from_camera * turn * -Eigen::Vector3d::UnitZ();

  // Move the board's centre across the image until its box sits at `place`; back it off when
  // it cannot fit.
  const double m = spec.image_margin_px;
  Eigen::Vector2d centre_px(in.u0, in.v0);
  bool placed = false;
  for (int it = 0; it < 100 && !placed; ++it) {
    const Eigen::Vector2d n = camera.PixelToNormalized(centre_px);
    b.center_world =
        camera.center_world() + world_from_camera * (depth_m * Eigen::Vector3d(n.x(), n.y(), 1.0));
    const PixelBox box = OutlineBox(b, camera);
    const double room_u = in.width_px - 2.0 * m - (box.u1 - box.u0);
    const double room_v = in.height_px - 2.0 * m - (box.v1 - box.v0);
    if (!box.in_front || room_u < 0.0 || room_v < 0.0) {
      depth_m *= 1.05;
      continue;
    }
    const Eigen::Vector2d target(m - 0.5 + place.x() * room_u, m - 0.5 + place.y() * room_v);
    const Eigen::Vector2d shift = target - Eigen::Vector2d(box.u0, box.v0);
    placed = shift.norm() < 0.05 && box.Inside(in, m - 0.1);
    centre_px += shift;
  }
  LOOKOUT_CHECK(placed) << "cannot place the " << SideName(side) << " camera's board view " << view
                        << " inside its " << in.width_px << "x" << in.height_px
                        << " image: use a smaller board or a smaller max_tilt_deg";
  shot.distance_m = depth_m;
  for (int row = 0; row < spec.board.rows; ++row) {
    for (int col = 0; col < spec.board.cols; ++col) {
      const Eigen::Vector2d p = spec.board.CornerOnBoard(col, row);
      const Eigen::Vector3d world = b.center_world + p.x() * b.right_world + p.y() * b.up_world;
      shot.corners_px.push_back(*camera.Project(world));  // in front: the outline is
    }
  }
  return shot;
}

// Whole board `margin` pixels inside the image: the point is seen, and exact, there.
void SeeFrom(const Camera (&cameras)[2], SessionPoint* point, double margin) {
  for (int c = 0; c < 2; ++c) {
    const Intrinsics& in = cameras[c].intrinsics();
    point->seen[c] = OutlineBox(point->board, cameras[c]).Inside(in, margin);
    if (point->seen[c]) point->pixel[c] = *cameras[c].Project(point->position_ship_m);
  }
}

constexpr double kSeenMarginPx = 3.0;  // as the rig's hull points (HullPointsOfMarkers)
constexpr double kGapPx = 4.0;         // between landmark boards in an image

// Landmarks: a board facing the rig at each, ranges log-spaced over their strata, bearings
// over shuffled strata of the field of view, elevations anywhere the cameras see at that range.
std::vector<SessionPoint> PlaceLandmarks(const CalibrationSessionSpec& spec,
                                         const Camera (&cameras)[2], double camera_height_m,
                                         const std::vector<SessionPoint>& hull_points) {
  const Intrinsics& in = cameras[0].intrinsics();
  const double half_hfov = std::atan(0.5 * in.width_px / in.alpha_u);
  const double half_vfov = std::atan(0.5 * in.height_px / in.alpha_v);
  std::mt19937 rng(spec.seed * 7919u + 101u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = spec.landmarks;
  std::vector<int> bearing_stratum(n);
  std::iota(bearing_stratum.begin(), bearing_stratum.end(), 0);
  std::shuffle(bearing_stratum.begin(), bearing_stratum.end(), rng);

  std::vector<PixelBox> taken[2];
  for (const SessionPoint& h : hull_points) {
    for (int c = 0; c < 2; ++c) taken[c].push_back(OutlineBox(h.board, cameras[c]));
  }
  std::vector<SessionPoint> landmarks;
  int single = 0;
  const int max_single = static_cast<int>(std::floor(spec.max_single_camera_share * n));
  for (int k = 0; k < n; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      const double range_share = (k + uniform(rng)) / n;
      const double range_m =
          spec.min_landmark_range_m *
          std::pow(spec.max_landmark_range_m / spec.min_landmark_range_m, range_share);
      // Its own bearing stratum first; anywhere once that proves crowded.
      const double b = attempt < 100 ? (bearing_stratum[k] + uniform(rng)) / n : uniform(rng);
      const double bearing = (2.0 * b - 1.0) * 0.97 * half_hfov;
      const double size_m = std::max(0.2, spec.landmark_span_px * range_m / in.alpha_u);
      // An elevation between the lowest (standing on the sea) and the highest the cameras see,
      // drawn toward the low end (buoys and pier corners stand low; a uniform draw leaves the
      // sea in the image nearly empty, for the far boards stand tall to span enough pixels).
      const double low =
          std::max(std::atan((0.5 * size_m + 0.3 - camera_height_m) / range_m), -0.95 * half_vfov);
      const double high = std::min(
          std::atan((spec.max_landmark_height_m - camera_height_m) / range_m), 0.95 * half_vfov);
      if (low > high) continue;
      const double elevation = low + (high - low) * std::pow(uniform(rng), 2.0);
      SessionPoint p;
      p.name = std::string("lm") + (k < 9 ? "0" : "") + std::to_string(k + 1);
      p.position_ship_m = Eigen::Vector3d(range_m * std::sin(bearing),
                                          camera_height_m + range_m * std::tan(elevation),
                                          range_m * std::cos(bearing));
      // Upright, facing the middle of the rig; the checker turned like the hull markers'.
      p.board.center_world = p.position_ship_m;
      p.board.right_world = Eigen::Vector3d(std::cos(bearing), 0.0, -std::sin(bearing));
      p.board.up_world = Eigen::Vector3d::UnitY();
      p.board.normal_world = -Eigen::Vector3d(std::sin(bearing), 0.0, std::cos(bearing));
      p.board.half_size_m = 0.5 * size_m;
      p.board.turn_rad = DegToRad(15.0);
      SeeFrom(cameras, &p, kSeenMarginPx);
      if (!p.seen[0] && !p.seen[1]) continue;
      const bool one_only = p.seen[0] != p.seen[1];
      if (one_only && single >= max_single) continue;
      PixelBox box[2];
      bool clear = true;
      for (int c = 0; c < 2 && clear; ++c) {
        box[c] = OutlineBox(p.board, cameras[c]);
        for (const PixelBox& other : taken[c]) clear = clear && !box[c].Near(other, kGapPx);
      }
      if (!clear) continue;
      for (int c = 0; c < 2; ++c) taken[c].push_back(box[c]);
      single += one_only ? 1 : 0;
      landmarks.push_back(p);
      placed = true;
    }
    LOOKOUT_CHECK(placed) << "could place only " << k << " of " << n
                          << " landmarks in view without overlapping: ask for fewer landmarks"
                          << " or a smaller landmark_span_px";
  }
  return landmarks;
}

}  // namespace

CalibrationSessionPlan PlanCalibrationSession(const Scenario& scenario,
                                              const CalibrationSessionSpec& spec) {
  spec.Check();
  CalibrationSessionPlan plan;
  plan.rig = ScenarioRig(scenario);
  const Attitude level;  // in harbour: world == ship
  const Camera cameras[2] = {plan.rig.left.InWorld(level), plan.rig.right.InWorld(level)};
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int view = 0; view < spec.views; ++view) {
      plan.shots[static_cast<int>(side)].push_back(
          PoseBoard(cameras[static_cast<int>(side)], spec, side, view));
    }
  }

  std::vector<SessionPoint> hull;
  const std::vector<PlacedBoard> hull_boards = PlaceHullMarkers(scenario.rig.hull_markers, level);
  for (size_t k = 0; k < hull_boards.size(); ++k) {
    SessionPoint p;
    p.name = scenario.rig.hull_markers[k].name;
    p.hull_marker = true;
    p.position_ship_m = scenario.rig.hull_markers[k].position_ship_m;
    p.board = hull_boards[k];
    SeeFrom(cameras, &p, kSeenMarginPx);
    hull.push_back(p);
  }
  plan.points = PlaceLandmarks(spec, cameras, plan.rig.HeightM(), hull);
  plan.points.insert(plan.points.end(), hull.begin(), hull.end());

  std::mt19937 rng(spec.seed * 7919u + 303u);
  std::normal_distribution<double> noise(0.0, spec.survey_noise_m);
  for (SessionPoint& p : plan.points) {
    p.surveyed_m = p.position_ship_m;
    if (spec.survey_noise_m > 0.0) p.surveyed_m += DrawVector3(noise, rng);
  }
  return plan;
}

}  // namespace lookout
