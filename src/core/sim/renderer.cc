#include "core/sim/renderer.h"

#include "core/geometry/earth.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {

namespace {

constexpr int kBoardSamples = 16;  // per pixel side on hull-marker edges

// n x n multi-jittered offsets in [-0.5, 0.5) whose x and y values are all distinct.
std::vector<Eigen::Vector2f> MultiJitteredOffsets(int n) {
  std::vector<Eigen::Vector2f> offsets;
  const float nn = static_cast<float>(n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      offsets.emplace_back((i * n + j + 0.5f) / nn - 0.5f, (j * n + i + 0.5f) / nn - 0.5f);
    }
  }
  return offsets;
}

}  // namespace

ViewRenderer::ViewRenderer(const RigCamera& rig_camera, int supersampling)
    : intrinsics_(rig_camera.intrinsics), n_(std::max(1, supersampling)) {
  offsets_ = MultiJitteredOffsets(n_);
  board_offsets_ = MultiJitteredOffsets(std::max(n_, kBoardSamples));
  const Camera camera = rig_camera.InShip();
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  table_.resize(static_cast<size_t>(w) * h * 6);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector2d c = camera.PixelToNormalized(Eigen::Vector2d(u, v));
        const Eigen::Vector2d du = camera.PixelToNormalized(Eigen::Vector2d(u + 0.5, v)) -
                                   camera.PixelToNormalized(Eigen::Vector2d(u - 0.5, v));
        const Eigen::Vector2d dv = camera.PixelToNormalized(Eigen::Vector2d(u, v + 0.5)) -
                                   camera.PixelToNormalized(Eigen::Vector2d(u, v - 0.5));
        float* t = &table_[(static_cast<size_t>(v) * w + u) * 6];
        t[0] = static_cast<float>(c.x());
        t[1] = static_cast<float>(c.y());
        t[2] = static_cast<float>(du.x());
        t[3] = static_cast<float>(du.y());
        t[4] = static_cast<float>(dv.x());
        t[5] = static_cast<float>(dv.y());
      }
    }
  });
}

Eigen::Vector3d ViewRenderer::CameraRay(int u, int v, float du, float dv) const {
  const float* t = &table_[(static_cast<size_t>(v) * intrinsics_.width_px + u) * 6];
  // Doubles from here: the table's floats are exact to 1e-7 of a pixel's angle, but rays
  // that reach 20 km need double arithmetic for sub-pixel positions on the sea.
  return Eigen::Vector3d(double(t[0]) + double(t[2]) * du + double(t[4]) * dv,
                         double(t[1]) + double(t[3]) * du + double(t[5]) * dv, 1.0);
}

namespace {

// A vessel in front of the camera and the pixels that can show it.
struct Placed {
  PlacedVessel vessel;
  cv::Rect rect;
};

// Pixel rectangle that can hold the vessel, from its box corners; empty when out of view.
cv::Rect ScreenRect(const VesselModel& model, const VesselPose& pose, const Camera& camera) {
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d local((c & 1) ? model.box_max.x() : model.box_min.x(),
                                (c & 2) ? model.box_max.y() : model.box_min.y(),
                                (c & 4) ? model.box_max.z() : model.box_min.z());
    const Eigen::Vector3d world = pose.position_world + pose.world_from_local * local;
    const std::optional<Eigen::Vector2d> px = camera.Project(world);
    if (!px) return {};  // straddles the camera plane: never so close in these scenes
    u0 = std::min(u0, px->x());
    v0 = std::min(v0, px->y());
    u1 = std::max(u1, px->x());
    v1 = std::max(v1, px->y());
  }
  const Intrinsics& in = camera.intrinsics();
  const cv::Rect image(0, 0, in.width_px, in.height_px);
  if (u1 < -2 || v1 < -2 || u0 > in.width_px + 2 || v0 > in.height_px + 2) return {};
  const int x0 = static_cast<int>(std::floor(u0)) - 2, y0 = static_cast<int>(std::floor(v0)) - 2;
  const int x1 = static_cast<int>(std::ceil(u1)) + 2, y1 = static_cast<int>(std::ceil(v1)) + 2;
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & image;
}

struct RowStat {
  int min_u = 1 << 30, max_u = -1, covered = 0;
};

}  // namespace

RenderedView ViewRenderer::Render(const SceneModel& scene, const std::vector<VesselPose>& poses,
                                  const Camera& camera, const SeaSkyShader& shader,
                                  const Eigen::Vector3f& gain, double blur_px, double noise_sigma,
                                  uint64_t noise_seed, const std::vector<PlacedBoard>& boards,
                                  RenderScratch* scratch) const {
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  const Eigen::Matrix3d world_from_camera = camera.camera_from_world().transpose();
  const Eigen::Vector3d eye = camera.center_world();
  const double pixel_angle = 1.0 / intrinsics_.alpha_u;
  // A ray grazes the sea where its angle to the Earth's centre equals asin(R / |eye - centre|).
  const Eigen::Vector3d to_center = EarthCenterWorld() - eye;
  const Eigen::Vector3d center_dir = to_center.normalized();
  const double ratio = kEarthRadiusM / to_center.norm();
  const double cos_tangent = std::sqrt(1.0 - ratio * ratio);
  const double nn = static_cast<double>(offsets_.size());

  scratch->radiance.create(h, w, CV_32FC3);
  cv::Mat& radiance = scratch->radiance;
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      auto* out = radiance.ptr<cv::Vec3f>(v);
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d dir = (world_from_camera * CameraRay(u, v, 0, 0)).normalized();
        Eigen::Vector3f rgb;
        if (std::abs(dir.dot(center_dir) - cos_tangent) < 2.5 * pixel_angle) {
          rgb.setZero();
          for (const Eigen::Vector2f& o : offsets_) {
            const Eigen::Vector3d d =
                (world_from_camera * CameraRay(u, v, o.x(), o.y())).normalized();
            rgb += shader.Shade(eye, d, pixel_angle);
          }
          rgb /= static_cast<float>(nn);
        } else {
          rgb = shader.Shade(eye, dir, pixel_angle);
        }
        out[u] = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
      }
    }
  });

  RenderedView view;
  view.vessels.resize(poses.size());
  std::vector<Placed> placed;
  for (size_t i = 0; i < poses.size(); ++i) {
    const cv::Rect rect = ScreenRect(scene.vessels()[i], poses[i], camera);
    if (rect.empty()) continue;
    view.vessels[i].in_front = true;
    placed.push_back({PlaceVessel(i, poses[i], eye), rect});
  }
  std::vector<const PlacedVessel*> placed_by_index(poses.size(), nullptr);
  for (const Placed& p : placed) placed_by_index[p.vessel.index] = &p.vessel;
  std::vector<RowStat> stats(static_cast<size_t>(h) * poses.size());
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    std::vector<const PlacedVessel*> here;
    std::vector<int> samples_on(poses.size());
    for (int v = rows.start; v < rows.end; ++v) {
      auto* out = radiance.ptr<cv::Vec3f>(v);
      for (int u = 0; u < w; ++u) {
        here.clear();
        for (const Placed& p : placed) {
          if (p.rect.contains(cv::Point(u, v))) here.push_back(&p.vessel);
        }
        if (here.empty()) continue;
        Eigen::Vector3f on_vessels = Eigen::Vector3f::Zero();
        int covered = 0;
        std::fill(samples_on.begin(), samples_on.end(), 0);
        for (const Eigen::Vector2f& o : offsets_) {
          const Eigen::Vector3d d =
              (world_from_camera * CameraRay(u, v, o.x(), o.y())).normalized();
          const std::optional<VesselHit> hit = scene.NearestVesselHit(here, eye, d);
          if (!hit) continue;
          const Eigen::Vector3d normal_world =
              placed_by_index[hit->index]->local_from_world.transpose() * hit->hit.normal_local;
          const Eigen::Vector3f albedo = scene.vessels()[hit->index].parts[hit->hit.part].albedo;
          on_vessels += shader.Haze(shader.ShadeSurface(albedo, normal_world), hit->hit.t);
          ++covered;
          ++samples_on[hit->index];
        }
        if (covered == 0) continue;
        const float bg_share = static_cast<float>((nn - covered) / nn);
        const cv::Vec3f bg = out[u];
        const Eigen::Vector3f mixed =
            on_vessels / static_cast<float>(nn) + Eigen::Vector3f(bg[0], bg[1], bg[2]) * bg_share;
        out[u] = cv::Vec3f(mixed.x(), mixed.y(), mixed.z());
        for (const PlacedVessel* p : here) {
          if (samples_on[p->index] == 0) continue;
          RowStat& s = stats[static_cast<size_t>(v) * poses.size() + p->index];
          s.min_u = std::min(s.min_u, u);
          s.max_u = std::max(s.max_u, u);
          ++s.covered;
        }
      }
    }
  });
  for (size_t i = 0; i < poses.size(); ++i) {
    VesselView& vv = view.vessels[i];
    int min_v = -1, max_v = -1, min_u = 1 << 30, max_u = -1;
    for (int v = 0; v < h; ++v) {
      const RowStat& s = stats[static_cast<size_t>(v) * poses.size() + i];
      if (s.covered == 0) continue;
      vv.covered_pixels += s.covered;
      if (min_v < 0) min_v = v;
      max_v = v;
      min_u = std::min(min_u, s.min_u);
      max_u = std::max(max_u, s.max_u);
    }
    if (vv.covered_pixels > 0) {
      vv.u_min = min_u - 0.5;
      vv.u_max = max_u + 0.5;
      vv.v_min = min_v - 0.5;
      vv.v_max = max_v + 0.5;
    }
  }

  for (const PlacedBoard& board : boards) DrawBoard(board, camera, shader, &radiance);

  // Optics: a Gaussian spread, so that edges are as smooth as a real lens makes them.
  if (blur_px > 0.0) cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), blur_px);
  // Sensor: per-channel gain, noise, 8-bit BGR.
  cv::Mat& noise = scratch->noise;
  noise.create(h, w, CV_32FC3);
  noise.setTo(cv::Scalar::all(0));
  if (noise_sigma > 0.0) {
    cv::RNG rng(noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
  }
  view.image.create(h, w, CV_8UC3);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const auto* in = radiance.ptr<cv::Vec3f>(v);
      const auto* nz = noise.ptr<cv::Vec3f>(v);
      auto* out = view.image.ptr<cv::Vec3b>(v);
      for (int u = 0; u < w; ++u) {
        for (int c = 0; c < 3; ++c) {
          // Radiance is RGB; the image is BGR.
          const float value = 255.0f * gain[2 - c] * in[u][2 - c] + nz[u][c];
          out[u][c] = cv::saturate_cast<uchar>(value);
        }
      }
    }
  });
  return view;
}

namespace {

// Where a ray from `eye` along `dir` meets the board's plane, in metres along its right and up
// axes; nullopt when it runs parallel to it or away from its front.
std::optional<Eigen::Vector2d> OnBoardPlane(const PlacedBoard& b, const Eigen::Vector3d& eye,
                                            const Eigen::Vector3d& dir, double* distance) {
  const double facing = dir.dot(b.normal_world);
  if (facing >= -1e-12) return std::nullopt;
  const double t = (b.center_world - eye).dot(b.normal_world) / facing;
  if (t <= 0.0) return std::nullopt;
  const Eigen::Vector3d p = eye + t * dir - b.center_world;
  if (distance) *distance = t * dir.norm();
  return Eigen::Vector2d(p.dot(b.right_world), p.dot(b.up_world));
}

// Which side of each of the board's four edges a board point lies on (four bits), and which
// convex region of its face (the checker's quadrant from its two middle lines, or the
// chessboard's square) above them.
int LineSides(const PlacedBoard& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d h = b.HalfExtentM();
  const int edges =
      (p.x() > -h.x()) | (p.x() > h.x()) << 1 | (p.y() > -h.y()) << 2 | (p.y() > h.y()) << 3;
  if (b.chessboard) return edges | b.chessboard->Region(p) << 4;
  const Eigen::Vector2d q = CheckerCoordinates(b, p);
  return edges | (q.x() > 0.0) << 4 | (q.y() > 0.0) << 5;
}

}  // namespace

void ViewRenderer::DrawBoard(const PlacedBoard& board, const Camera& camera,
                             const SeaSkyShader& shader, cv::Mat* radiance) const {
  const Eigen::Vector2d h = board.HalfExtentM();
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (const Eigen::Vector3d& point : BoardOutline(board)) {
    const std::optional<Eigen::Vector2d> px = camera.Project(point);
    if (!px) return;  // straddles the camera plane: not in view
    u0 = std::min(u0, px->x());
    v0 = std::min(v0, px->y());
    u1 = std::max(u1, px->x());
    v1 = std::max(v1, px->y());
  }
  const cv::Rect rect =
      cv::Rect(static_cast<int>(std::floor(u0)) - 2, static_cast<int>(std::floor(v0)) - 2,
               static_cast<int>(std::ceil(u1 - u0)) + 5, static_cast<int>(std::ceil(v1 - v0)) + 5) &
      cv::Rect(0, 0, intrinsics_.width_px, intrinsics_.height_px);
  if (rect.empty()) return;
  const Eigen::Matrix3d world_from_camera = camera.camera_from_world().transpose();
  const Eigen::Vector3d eye = camera.center_world();
  const double nn = static_cast<double>(board_offsets_.size());
  // Radiance of the face at a board point seen from `distance` metres.
  const auto face = [&](const Eigen::Vector2d& p, double distance) {
    const Eigen::Vector3f albedo = board.chessboard ? board.chessboard->Albedo(p)
                                                    : CheckerAlbedo(CheckerCoordinates(board, p));
    return shader.Haze(shader.ShadeSurface(albedo, board.normal_world), distance);
  };
  const auto inside = [h](const Eigen::Vector2d& p) {
    return std::abs(p.x()) <= h.x() && std::abs(p.y()) <= h.y();
  };
  cv::parallel_for_(cv::Range(rect.y, rect.y + rect.height), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      auto* out = radiance->ptr<cv::Vec3f>(v);
      for (int u = rect.x; u < rect.x + rect.width; ++u) {
        // The pixel's corners on the board: when no line separates them, nothing crosses it.
        bool uniform = true;
        int sides = -1;
        for (int c = 0; c < 4 && uniform; ++c) {
          const Eigen::Vector3d d =
              world_from_camera * CameraRay(u, v, (c & 1) ? 0.5f : -0.5f, (c & 2) ? 0.5f : -0.5f);
          const std::optional<Eigen::Vector2d> p = OnBoardPlane(board, eye, d, nullptr);
          const int bits = p ? LineSides(board, *p) : -2;
          uniform = bits != -2 && (sides == -1 || bits == sides);
          sides = bits;
        }
        const cv::Vec3f bg = out[u];
        Eigen::Vector3f rgb = Eigen::Vector3f(bg[0], bg[1], bg[2]);
        if (uniform) {
          double distance = 0.0;
          const Eigen::Vector3d d = world_from_camera * CameraRay(u, v, 0.0f, 0.0f);
          const std::optional<Eigen::Vector2d> p = OnBoardPlane(board, eye, d, &distance);
          if (!p || !inside(*p)) continue;
          rgb = face(*p, distance);
        } else {
          Eigen::Vector3f on_board = Eigen::Vector3f::Zero();
          int covered = 0;
          for (const Eigen::Vector2f& o : board_offsets_) {
            double distance = 0.0;
            const Eigen::Vector3d d = world_from_camera * CameraRay(u, v, o.x(), o.y());
            const std::optional<Eigen::Vector2d> p = OnBoardPlane(board, eye, d, &distance);
            if (!p || !inside(*p)) continue;
            on_board += face(*p, distance);
            ++covered;
          }
          if (covered == 0) continue;
          rgb = on_board / static_cast<float>(nn) + rgb * static_cast<float>((nn - covered) / nn);
        }
        out[u] = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
      }
    }
  });
}

}  // namespace lookout
