#pragma once

namespace lookout {

inline constexpr double kNauticalMileM = 1852.0;
inline constexpr double kKnotMps = kNauticalMileM / 3600.0;  // one knot in metres per second

}  // namespace lookout
