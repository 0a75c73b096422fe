#pragma once

#include "core/sim/scenario.h"

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// A vessel or fixed obstacle as a few convex polyhedra (hull, superstructure, bridge, funnel,
// mast...) in its own frame: x to its starboard, y up, z towards its bow; origin on the
// waterline amidships.
struct ConvexPart {
  // Half-spaces n . p <= d, stored as (n, d) with |n| = 1.
  std::vector<Eigen::Vector4d> planes;
  Eigen::Vector3d box_min, box_max;  // axis-aligned bounds, for a quick reject
  Eigen::Vector3f albedo;            // linear RGB 0..1
};

struct NamedPoint {
  std::string name;  // "bow", "stern", "bridge", "mast_top", "top"
  Eigen::Vector3d local_m;
};

struct VesselModel {
  std::vector<ConvexPart> parts;
  Eigen::Vector3d box_min, box_max;
  std::vector<NamedPoint> reference_points;
  double length_m = 0.0;
};

struct RayHit {
  double t = 0.0;
  Eigen::Vector3d normal_local;  // outward normal of the face hit
  int part = -1;
};

VesselModel BuildVesselModel(const TargetSpec& spec);

// Nearest hit of origin + t dir (t > 0) with the model, all in the vessel's frame.
std::optional<RayHit> IntersectVessel(const VesselModel& model, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& dir);

}  // namespace lookout
