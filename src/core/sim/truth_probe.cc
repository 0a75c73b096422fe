#include "core/sim/truth_probe.h"

#include <algorithm>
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

std::vector<ProbeHit> ProbeVesselsInWindow(const SceneModel& scene,
                                           const std::vector<PlacedVessel>& placed_vessels,
                                           const Camera& camera, const Eigen::Vector2d& pixel,
                                           double radius_px) {
  std::vector<const PlacedVessel*> placed;
  for (const PlacedVessel& p : placed_vessels) placed.push_back(&p);
  struct Seen {
    ProbeHit hit;
    double d2;
  };
  std::vector<Seen> seen;  // one per vessel
  const int r = static_cast<int>(std::floor(radius_px));
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      const std::optional<ProbeHit> hit = CastRay(scene, placed, camera, pixel + Eigen::Vector2d(du, dv));
      if (!hit) continue;
      const double d2 = du * du + dv * dv;
      auto same = std::find_if(seen.begin(), seen.end(), [&](const Seen& s) { return s.hit.vessel == hit->vessel; });
      if (same == seen.end()) {
        seen.push_back({*hit, d2});
      } else if (d2 < same->d2) {
        *same = {*hit, d2};
      }
    }
  }
  std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) { return a.d2 < b.d2; });
  std::vector<ProbeHit> hits;
  for (const Seen& s : seen) hits.push_back(s.hit);
  return hits;
}

}  // namespace lookout
