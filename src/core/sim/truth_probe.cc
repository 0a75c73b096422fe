#include "core/sim/truth_probe.h"

#include "core/geometry/earth.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {
namespace {

std::optional<ProbeHit> CastRay(const SceneModel& scene,
                                const std::vector<const PlacedVessel*>& placed,
                                const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d eye = camera.center_world();
  const Eigen::Vector3d dir = camera.Unproject(pixel);
  const std::optional<VesselHit> hit = scene.NearestVesselHit(placed, eye, dir);
  if (!hit) return std::nullopt;
  return ProbeHit{static_cast<int>(hit->index), eye + hit->hit.t * dir, hit->hit.t};
}

}  // namespace

std::vector<ProbeHit> ProbeWindow(const SceneModel& scene,
                                  const std::vector<PlacedVessel>& placed_vessels,
                                  const Camera& camera, const Eigen::Vector2d& pixel,
                                  double radius_px) {
  std::vector<const PlacedVessel*> placed;
  for (const PlacedVessel& p : placed_vessels) placed.push_back(&p);
  std::vector<ProbeHit> hits;
  if (std::optional<ProbeHit> hit = CastRay(scene, placed, camera, pixel)) hits.push_back(*hit);
  const int r = static_cast<int>(std::floor(radius_px));
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      if (du == 0 && dv == 0) continue;
      if (std::optional<ProbeHit> hit =
              CastRay(scene, placed, camera, pixel + Eigen::Vector2d(du, dv))) {
        hits.push_back(*hit);
      }
    }
  }
  return hits;
}

}  // namespace lookout
