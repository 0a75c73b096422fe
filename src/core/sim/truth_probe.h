#pragma once

#include "core/geometry/camera.h"
#include "core/sim/scene.h"

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// What the simulator put behind a pixel: which vessel and where on it.
struct ProbeHit {
  int vessel = -1;          // index into the scenario's targets
  Eigen::Vector3d world_m;  // the surface point hit
  double distance_m = 0.0;  // from the camera
};

// What the simulator put behind each whole pixel of the square window within `radius_px` of
// `pixel` of `camera`, with the vessels placed for that camera's eye (SceneModel::PlaceVessels
// at its capture time): one hit per pixel that sees a vessel, the centre pixel's first. A
// matching window that holds a vessel's edge sees that vessel even where its centre looks
// through a gap; one on a depth edge (a nearer vessel or deck structure hiding a farther one)
// sees both depths. Empty when the whole window sees sea or sky. Used to score measurements
// against ground truth.
std::vector<ProbeHit> ProbeWindow(const SceneModel& scene, const std::vector<PlacedVessel>& placed,
                                  const Camera& camera, const Eigen::Vector2d& pixel,
                                  double radius_px);

}  // namespace lookout
