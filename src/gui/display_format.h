#pragma once

#include <QString>

namespace lookout::gui {

inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

// Texts for the officer. Unknown values (NaN) read "—".
QString FormatTime(double time_s);          // "mm:ss.s", or "h:mm:ss.s" past an hour
QString FormatRangeNm(double range_m);      // "0.82 NM"; 2 decimals below 10 NM
QString FormatRangeMetres(double range_m);  // "1520 m"
QString FormatAngle(double angle_deg);      // "045°", wrapped into [0, 360)
QString FormatSpeed(double speed_kn);       // "14.0 kn"
QString FormatTcpa(double tcpa_s);          // "12:30" (min:s), "-0:40" once passed

}  // namespace lookout::gui
