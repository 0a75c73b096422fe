#pragma once

#include "core/fusion/ais_contact.h"
#include "core/fusion/fusion_options.h"
#include "core/track/target.h"

namespace lookout {

// How well one camera target and one AIS contact agree in one frame.
struct GateResult {
  bool in_gate = false;
  double position_d2 = 0.0;           // squared Mahalanobis distance of the positions (2 d.o.f.)
  bool vector_compared = false;       // the camera's vector is settled and the contact has SOG/COG
  double velocity_d2 = 0.0;           // of the velocities over ground, when compared
  double range_residual_pct = 0.0;    // camera minus AIS, per cent of the AIS range
  double bearing_residual_deg = 0.0;  // camera minus AIS
  double cost() const { return position_d2 + (vector_compared ? velocity_d2 : 0.0); }
};

// The gate of one pair (both placed in the world frame). Position: the difference resolved
// along and across the line of sight, against the sum of the track's covariance, the camera's
// range bias (range_bias_share), the AIS position error, latency x speed, the heading error as
// a turn about own ship and half a hull each way. Velocity, once the camera's course and speed
// s.d. are below the settled bounds and its motion is over ground: against the track's velocity
// covariance plus the AIS SOG/COG errors. In the gate when each distance is below gate_chi2.
GateResult GateTargetContact(const Target& target, const AisContact& contact,
                             const FusionOptions& options);

}  // namespace lookout
