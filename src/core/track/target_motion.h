#pragma once

#include "core/track/kalman.h"
#include "core/track/target.h"

#include <optional>

namespace lookout {

// Fills a target's position, range, bearing, relative and true course and speed with their
// standard deviations, CPA, TCPA, BCR and BCT from its Kalman state. With own ship's velocity
// over ground in the world frame (`own_velocity_mps`) the filter's velocity is the target's
// over ground and relative velocity = it - own velocity; without, the filter's velocity is the
// relative one, the "true" figures repeat it and true_motion_valid is false.
// `motion_known` false (still acquiring): position only, the motion figures are NaN.
// `centre_offset_m` goes from the filter's reference point to the hull's centre (HullCentre):
// position, range, bearing, CPA and BCR are the centre's; the covariance is the filter's.
void DescribeMotion(const ConstantVelocityKalman& filter,
                    const std::optional<Eigen::Vector2d>& own_velocity_mps, bool motion_known,
                    const Eigen::Vector2d& centre_offset_m, Target* target);

}  // namespace lookout
