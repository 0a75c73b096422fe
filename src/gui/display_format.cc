#include "gui/display_format.h"

#include <cmath>
#include <cstdint>

namespace lookout::gui {
namespace {

const QString kUnknown = QStringLiteral("—");

}  // namespace

QString FormatTime(double time_s) {
  if (!std::isfinite(time_s) || time_s < 0.0) time_s = 0.0;
  const auto tenths = static_cast<int64_t>(std::llround(time_s * 10.0));
  const int64_t hours = tenths / 36000;
  const int64_t minutes = (tenths / 600) % 60;
  const double seconds = static_cast<double>(tenths % 600) / 10.0;
  const QString mm_ss = QStringLiteral("%1:%2")
                            .arg(minutes, 2, 10, QLatin1Char('0'))
                            .arg(seconds, 4, 'f', 1, QLatin1Char('0'));
  return hours > 0 ? QStringLiteral("%1:%2").arg(hours).arg(mm_ss) : mm_ss;
}

QString FormatRangeNm(double range_m) {
  if (!std::isfinite(range_m)) return kUnknown;
  const double nm = range_m / kMetresPerNauticalMile;
  return QStringLiteral("%1 NM").arg(nm, 0, 'f', nm < 10.0 ? 2 : 1);
}

QString FormatRangeMetres(double range_m) {
  if (!std::isfinite(range_m)) return kUnknown;
  return QStringLiteral("%1 m").arg(std::lround(range_m));
}

QString FormatAngle(double angle_deg) {
  if (!std::isfinite(angle_deg)) return kUnknown;
  long degrees = std::lround(std::fmod(angle_deg, 360.0));
  if (degrees < 0) degrees += 360;
  if (degrees >= 360) degrees -= 360;
  return QStringLiteral("%1°").arg(degrees, 3, 10, QLatin1Char('0'));
}

QString FormatSpeed(double speed_kn) {
  if (!std::isfinite(speed_kn)) return kUnknown;
  return QStringLiteral("%1 kn").arg(speed_kn, 0, 'f', 1);
}

QString FormatTcpa(double tcpa_s) {
  if (!std::isfinite(tcpa_s)) return kUnknown;
  const long total = std::lround(std::fabs(tcpa_s));
  return QStringLiteral("%1%2:%3")
      .arg(tcpa_s < 0.0 && total > 0 ? QStringLiteral("-") : QString())
      .arg(total / 60)
      .arg(total % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace lookout::gui
