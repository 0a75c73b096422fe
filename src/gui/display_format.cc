#include "gui/display_format.h"

#include <cmath>
#include <cstdint>

#include <QObject>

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

QString FormatDirection(double angle_deg, const std::optional<double>& heading_deg) {
  if (!heading_deg || !std::isfinite(angle_deg)) return FormatAngle(angle_deg);
  return FormatAngle(angle_deg + *heading_deg) + QLatin1Char('T');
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

namespace {

QString DegreesMinutes(double value_deg, int degree_digits, QChar positive, QChar negative) {
  if (!std::isfinite(value_deg)) return QStringLiteral("—");
  const double magnitude = std::abs(value_deg);
  int degrees = static_cast<int>(magnitude);
  double minutes = (magnitude - degrees) * 60.0;
  if (minutes >= 59.9995) {  // would print as 60.000
    ++degrees;
    minutes = 0.0;
  }
  return QStringLiteral("%1°%2′%3")
      .arg(degrees, degree_digits, 10, QLatin1Char('0'))
      .arg(minutes, 6, 'f', 3, QLatin1Char('0'))
      .arg(value_deg < 0.0 ? negative : positive);
}

}  // namespace

QString FormatLatitude(double lat_deg) {
  return DegreesMinutes(lat_deg, 2, QLatin1Char('N'), QLatin1Char('S'));
}

QString FormatLongitude(double lon_deg) {
  return DegreesMinutes(lon_deg, 3, QLatin1Char('E'), QLatin1Char('W'));
}

QString OwnShipText(const OwnShipInput& own) {
  if (!own.heading_deg && !own.sog_kn && !own.position)
    return QObject::tr("no own-ship data: relative motion");
  const auto value = [](const std::optional<double>& v) { return v ? *v : NAN; };
  QString text = QObject::tr("HDG %1").arg(
      own.heading_deg ? QStringLiteral("%1°").arg(*own.heading_deg, 5, 'f', 1, QLatin1Char('0'))
                      : QStringLiteral("—"));
  if (own.heading_deg && !own.heading_source.empty())
    text += QLatin1Char(' ') + QString::fromStdString(own.heading_source);
  text += QObject::tr(" · COG %1 SOG %2")
              .arg(FormatAngle(value(own.cog_deg)), FormatSpeed(value(own.sog_kn)));
  if (own.position) {
    text += QStringLiteral(" · %1 %2")
                .arg(FormatLatitude(own.position->lat_deg), FormatLongitude(own.position->lon_deg));
  }
  return text;
}

}  // namespace lookout::gui
