#pragma once

#include "core/track/kalman.h"
#include "core/track/target.h"

namespace lookout {

// Fills a target's position, range, bearing, relative and true course and speed with their
// standard deviations, CPA, TCPA, BCR and BCT from its Kalman state. The world frame moves
// with own ship along +Z, so true velocity = relative velocity + (0, own speed).
// `motion_known` false (still acquiring): position only, the motion figures are NaN.
void DescribeMotion(const ConstantVelocityKalman& filter, double own_speed_kn, bool motion_known,
                    Target* target);

}  // namespace lookout
