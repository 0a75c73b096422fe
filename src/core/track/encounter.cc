#include "core/track/encounter.h"

#include <cmath>
#include <limits>

namespace lookout {

Encounter ComputeEncounter(const Eigen::Vector2d& xz_m, const Eigen::Vector2d& velocity_rel_mps) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kStillMps = 1e-3;
  Encounter e;
  const double v2 = velocity_rel_mps.squaredNorm();
  if (v2 < kStillMps * kStillMps) {
    e.cpa_m = xz_m.norm();
    e.tcpa_s = 0.0;
  } else {
    e.tcpa_s = -xz_m.dot(velocity_rel_mps) / v2;
    e.cpa_m = (xz_m + e.tcpa_s * velocity_rel_mps).norm();
  }
  // Crossing our heading line: x(t) = 0 with z(t) > 0 ahead, at t > 0.
  e.bcr_m = e.bct_s = kNan;
  if (std::abs(velocity_rel_mps.x()) > kStillMps) {
    const double t = -xz_m.x() / velocity_rel_mps.x();
    const double z = xz_m.y() + t * velocity_rel_mps.y();
    if (t > 0.0 && z > 0.0) {
      e.bct_s = t;
      e.bcr_m = z;
    }
  }
  return e;
}

}  // namespace lookout
