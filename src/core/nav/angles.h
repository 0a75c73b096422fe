#pragma once

#include <cmath>

namespace lookout {

// An angle in degrees wrapped into [0, 360): headings, bearings, courses.
inline double WrapDeg360(double deg) {
  double wrapped = std::fmod(deg, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;  // -1e-17 wraps to 360.0 in floating point
}

// An angle difference in degrees wrapped into [-180, 180): the short way round.
inline double WrapDeg180(double deg) { return WrapDeg360(deg + 180.0) - 180.0; }

}  // namespace lookout
