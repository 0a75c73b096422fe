#pragma once

#include "core/geometry/camera.h"

#include <optional>

namespace lookout {

// The sea-sky line a camera placed in the world should see: the image of the rays that graze
// the Earth's sphere (no refraction), lens distortion included.
struct HorizonLine {
  bool in_view = false;    // crosses the image at u = u0
  double v_px = 0.0;       // row at u = u0 (v_H of Eq. 7-3)
  double slope = 0.0;      // dv/du at u = u0 (image v grows downwards)
  double theta_deg = 0.0;  // angle on screen, positive counter-clockwise: -atan(slope)
};

// Row where the sea-sky line crosses column u, searched within [-height, 2 height].
std::optional<double> HorizonRowAt(const Camera& camera, double u);
HorizonLine ExpectedHorizon(const Camera& camera);

}  // namespace lookout
