#include "core/sim/truth_probe.h"

#include <cmath>

#include <Eigen/Dense>

#include "core/geometry/earth.h"

namespace lookout {
namespace {

std::optional<ProbeHit> CastRay(const SceneModel& scene, const std::vector<VesselPose>& poses,
                                const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d eye = camera.center_world();
  const Eigen::Vector3d dir = camera.Unproject(pixel);
  double nearest = IntersectSea(eye, dir).value_or(1e12);
  std::optional<ProbeHit> best;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Matrix3d local_from_world = poses[i].world_from_local.transpose();
    const std::optional<RayHit> hit = IntersectVessel(
        scene.vessels()[i], local_from_world * (eye - poses[i].position_world), local_from_world * dir);
    if (hit && hit->t < nearest) {
      nearest = hit->t;
      best = ProbeHit{static_cast<int>(i), eye + hit->t * dir, hit->t};
    }
  }
  return best;
}

}  // namespace

std::optional<ProbeHit> ProbeVessel(const SceneModel& scene, const Camera& camera, double time_s,
                                    const Eigen::Vector2d& pixel, double radius_px) {
  std::vector<VesselPose> poses;
  for (size_t i = 0; i < scene.vessels().size(); ++i) poses.push_back(scene.VesselAt(i, time_s));
  if (std::optional<ProbeHit> hit = CastRay(scene, poses, camera, pixel)) return hit;
  // Rings of whole pixels around it, nearest ring first; in a ring, the hit nearest the pixel.
  const int rings = static_cast<int>(std::floor(radius_px));
  for (int r = 1; r <= rings; ++r) {
    std::optional<ProbeHit> best;
    double best_d2 = 1e18;
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        if (std::max(std::abs(du), std::abs(dv)) != r) continue;
        const double d2 = du * du + dv * dv;
        if (d2 >= best_d2) continue;
        if (std::optional<ProbeHit> hit = CastRay(scene, poses, camera, pixel + Eigen::Vector2d(du, dv))) {
          best = hit;
          best_d2 = d2;
        }
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace lookout
