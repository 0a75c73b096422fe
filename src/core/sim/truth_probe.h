#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera.h"
#include "core/sim/scene.h"

namespace lookout {

// What the simulator put behind a pixel: which vessel and where on it.
struct ProbeHit {
  int vessel = -1;          // index into the scenario's targets
  Eigen::Vector3d world_m;  // the surface point hit
  double distance_m = 0.0;  // from the camera
};

// The vessel seen through `pixel` of `camera`, with the vessels placed for that camera's eye
// (SceneModel::PlaceVessels at its capture time), or, when that ray misses,
// through the nearest whole pixel within `radius_px` (a matching window that holds a vessel's
// edge belongs to that vessel, even where its centre looks through a gap). nullopt when all
// see sea or sky. Used to score measurements against ground truth.
std::optional<ProbeHit> ProbeVessel(const SceneModel& scene, const std::vector<PlacedVessel>& placed,
                                    const Camera& camera, const Eigen::Vector2d& pixel,
                                    double radius_px);

}  // namespace lookout
