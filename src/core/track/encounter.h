#pragma once

#include <Eigen/Core>

namespace lookout {

// The collision-avoidance figures of a target moving relative to own ship (ARPA, IMO
// MSC.192(79)): closest point of approach, time to it, and where and when it crosses the
// line ahead of our bow. Position and relative velocity in the world frame (X starboard,
// Z ahead). A target not moving relative to us keeps its range: CPA is its range now and
// TCPA is 0. BCR and BCT are NaN when it does not cross ahead in the future.
struct Encounter {
  double cpa_m = 0.0;
  double tcpa_s = 0.0;
  double bcr_m = 0.0;
  double bct_s = 0.0;
};

Encounter ComputeEncounter(const Eigen::Vector2d& xz_m, const Eigen::Vector2d& velocity_rel_mps);

}  // namespace lookout
