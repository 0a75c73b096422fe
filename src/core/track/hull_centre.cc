#include "core/track/hull_centre.h"

#include <algorithm>
#include <cmath>

namespace lookout {
namespace {

constexpr double kAcrossGain = 0.1;      // per frame: the extent changes as parts come and go
constexpr double kAlongGain = 0.05;      // per frame: a place on the ship, learnt slowly
constexpr double kMinAcrossShare = 0.5;  // |sin| of the angle to the line of sight (30 deg)
constexpr double kMaxOffsetM = 250.0;    // half the longest ship and some

Eigen::Vector2d AcrossUnit(const Eigen::Vector2d& xz) {
  const Eigen::Vector2d along = xz.normalized();
  return {along.y(), -along.x()};
}

double Smoothed(const std::optional<double>& old, double now, double gain) {
  return old ? *old + gain * (now - *old) : now;
}

}  // namespace

void HullCentre::MeasureAcross(double across_m) {
  if (!std::isfinite(across_m)) return;
  across_m_ = Smoothed(across_m_, std::clamp(across_m, -kMaxOffsetM, kMaxOffsetM), kAcrossGain);
}

void HullCentre::LearnAlongHull(const Eigen::Vector2d& reference_xz,
                                const Eigen::Vector2d& heading_unit) {
  if (!across_m_ || reference_xz.norm() < 1.0 || !heading_unit.allFinite()) return;
  const double share = heading_unit.dot(AcrossUnit(reference_xz));
  if (std::abs(share) < kMinAcrossShare) return;
  const double along = std::clamp(*across_m_ / share, -kMaxOffsetM, kMaxOffsetM);
  along_hull_m_ = Smoothed(along_hull_m_, along, kAlongGain);
  along_weight_ = std::min(1.0, along_weight_ + kAlongGain);
}

Eigen::Vector2d HullCentre::Offset(const Eigen::Vector2d& reference_xz,
                                   const std::optional<Eigen::Vector2d>& heading_unit) const {
  if (reference_xz.norm() < 1.0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d across = AcrossUnit(reference_xz);
  const Eigen::Vector2d across_part =
      across_m_ ? Eigen::Vector2d(*across_m_ * across) : Eigen::Vector2d::Zero();
  if (!along_hull_m_ || !heading_unit || !heading_unit->allFinite()) return across_part;
  // Across the line of sight as the extent shows it; along it from the place on the hull. The
  // bearing then does not follow the noise of the course, which turns the hull's direction.
  const Eigen::Vector2d along = reference_xz.normalized();
  return across_part + along_weight_ * *along_hull_m_ * heading_unit->dot(along) * along;
}

}  // namespace lookout
