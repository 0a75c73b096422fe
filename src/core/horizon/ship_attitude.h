#pragma once

#include "core/geometry/rig.h"
#include "core/horizon/sea_sky_line.h"

namespace lookout {

// Own-ship roll θZ and pitch θX from the sea-sky line (ch. 7.2.3).

// Eq. (7-13), (7-14) as printed, for one camera with intrinsics K and small angles φ to the
// ship; pitch corrected for the dip of the horizon below level for a camera `height_m` above
// the sea (the dissertation omits it; it biases pitch by ~0.14° at 20 m).
Attitude AttitudeFromLineClosedForm(const RigCamera& camera, double height_m,
                                    const SeaSkyLine& line);

struct AttitudeEstimate {
  bool valid = false;
  Attitude attitude;
  int cameras_used = 0;
  double residual_px = 0.0;  // RMS distance of the lines' points from the model's lines
};

// Roll and pitch that make both cameras' expected horizons (exact: Earth's sphere, lens
// distortion, every φ) pass through the detected lines' edge points (SeaSkyLine::support; the
// straight line's points when it has none), by Gauss-Newton from the closed form. `rig`
// holds each camera's rotation to the ship as measured for this frame (hull points) or as
// calibrated. Either line may be missing.
AttitudeEstimate EstimateAttitude(const StereoRig& rig, const SeaSkyLine& left,
                                  const SeaSkyLine& right);

}  // namespace lookout
