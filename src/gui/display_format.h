#pragma once

#include "core/pipeline/own_ship_input.h"

#include <optional>

#include <QString>

namespace lookout::gui {

inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

// Texts for the officer. Unknown values (NaN) read "—".
QString FormatTime(double time_s);          // "mm:ss.s", or "h:mm:ss.s" past an hour
QString FormatRangeNm(double range_m);      // "0.82 NM"; 2 decimals below 10 NM
QString FormatRangeMetres(double range_m);  // "1520 m"
QString FormatAngle(double angle_deg);      // "045°", wrapped into [0, 360)
// Bearings and courses as the officer reads them on radar and ECDIS, and as TTM sends them:
// true ("054°T") once own heading is known, else clockwise from own heading ("014°").
QString FormatDirection(double angle_deg, const std::optional<double>& heading_deg);
QString FormatSpeed(double speed_kn);  // "14.0 kn"
QString FormatTcpa(double tcpa_s);     // "12:30" (min:s), "-0:40" once passed
// "54°31.200′N", "010°25.200′E": degrees and decimal minutes, as on a chart plotter.
QString FormatLatitude(double lat_deg);
QString FormatLongitude(double lon_deg);
// "HDG 040.0° HEHDT · COG 041° SOG 12.0 kn · 54°31.200′N 010°25.200′E"; without any navigation
// data "no own-ship data: relative motion".
QString OwnShipText(const OwnShipInput& own);

}  // namespace lookout::gui
