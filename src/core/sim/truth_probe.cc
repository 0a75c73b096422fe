#include "core/sim/truth_probe.h"

#include <cmath>

#include <Eigen/Dense>

#include "core/geometry/earth.h"

namespace lookout {
namespace {

std::optional<ProbeHit> CastRay(const SceneModel& scene, const std::vector<const PlacedVessel*>& placed,
                                const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d eye = camera.center_world();
  const Eigen::Vector3d dir = camera.Unproject(pixel);
  const std::optional<VesselHit> hit = scene.NearestVesselHit(placed, eye, dir);
  if (!hit) return std::nullopt;
  return ProbeHit{static_cast<int>(hit->index), eye + hit->hit.t * dir, hit->hit.t};
}

}  // namespace

std::optional<ProbeHit> ProbeVessel(const SceneModel& scene, const std::vector<PlacedVessel>& placed_vessels,
                                    const Camera& camera, const Eigen::Vector2d& pixel,
                                    double radius_px) {
  std::vector<const PlacedVessel*> placed;
  for (const PlacedVessel& p : placed_vessels) placed.push_back(&p);
  if (std::optional<ProbeHit> hit = CastRay(scene, placed, camera, pixel)) return hit;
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
        if (std::optional<ProbeHit> hit = CastRay(scene, placed, camera, pixel + Eigen::Vector2d(du, dv))) {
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
