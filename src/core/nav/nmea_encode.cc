#include "core/nav/nmea_encode.h"

#include "core/nav/angles.h"
#include "core/nav/nmea_sentence.h"
#include "core/util/check.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace lookout {
namespace {

constexpr double kKmPerNm = 1.852;

std::string Fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string Speed(const std::optional<double>& kn, double scale = 1.0) {
  if (!kn) return "";
  LOOKOUT_CHECK(std::isfinite(*kn) && *kn >= 0.0) << "speed " << *kn << " kn";
  return Fixed(*kn * scale, 1);
}

// "045.0", wrapped after rounding so 359.96 is "000.0".
std::string Angle(const std::optional<double>& deg) {
  if (!deg) return "";
  LOOKOUT_CHECK(std::isfinite(*deg)) << "angle " << *deg;
  double rounded = std::round(WrapDeg360(*deg) * 10.0) / 10.0;
  if (rounded >= 360.0) rounded = 0.0;
  char text[16];
  std::snprintf(text, sizeof(text), "%05.1f", rounded);
  return text;
}

// ddmm.mmmmm (dddmm.mmmmm for longitude) and its hemisphere, from 1/100000 minutes.
void Coordinate(double deg, int degree_digits, char positive, char negative,
                std::vector<std::string>* fields) {
  const long long units = std::llround(std::abs(deg) * 6000000.0);
  char text[32];
  std::snprintf(text, sizeof(text), "%0*lld%02lld.%05lld", degree_digits, units / 6000000,
                units % 6000000 / 100000, units % 100000);
  fields->push_back(text);
  fields->push_back(std::string(1, deg < 0.0 ? negative : positive));
}

void Position(const std::optional<LatLon>& p, std::vector<std::string>* fields) {
  if (!p) {
    fields->insert(fields->end(), 4, "");
    return;
  }
  LOOKOUT_CHECK(std::isfinite(p->lat_deg) && std::abs(p->lat_deg) <= 90.0)
      << "latitude " << p->lat_deg;
  LOOKOUT_CHECK(std::isfinite(p->lon_deg) && std::abs(p->lon_deg) <= 180.0)
      << "longitude " << p->lon_deg;
  Coordinate(p->lat_deg, 2, 'N', 'S', fields);
  Coordinate(p->lon_deg, 3, 'E', 'W', fields);
}

// hhmmss.ss, rounded to the hundredth as a whole so 59.999 s does not print as "60.00".
std::string Time(const std::optional<UtcTime>& utc) {
  if (!utc) return "";
  constexpr long long kDayCs = 8640000;
  long long cs = std::llround(utc->SecondsOfDay() * 100.0) % kDayCs;
  if (cs < 0) cs += kDayCs;
  char text[16];
  std::snprintf(text, sizeof(text), "%02lld%02lld%02lld.%02lld", cs / 360000, cs / 6000 % 60,
                cs / 100 % 60, cs % 100);
  return text;
}

std::string Date(const std::optional<UtcDate>& date) {
  if (!date) return "";
  char text[16];
  std::snprintf(text, sizeof(text), "%02d%02d%02d", date->day, date->month, date->year % 100);
  return text;
}

std::string Frame(const std::string& talker, const char* formatter,
                  const std::vector<std::string>& fields) {
  LOOKOUT_CHECK(talker.size() == 2)
      << "NMEA talker must be two characters, got \"" << talker << "\"";
  std::string body = talker + formatter;
  for (const std::string& f : fields) body += "," + f;
  return FrameNmeaSentence('$', body);
}

}  // namespace

std::string EncodeRmc(const RmcData& d, const std::string& talker) {
  std::vector<std::string> f = {Time(d.utc), d.valid ? "A" : "V"};
  Position(d.position, &f);
  f.push_back(Speed(d.sog_kn));
  f.push_back(Angle(d.cog_deg));
  f.push_back(Date(d.date));
  if (d.magnetic_variation_deg) {
    f.push_back(Fixed(std::abs(*d.magnetic_variation_deg), 1));
    f.push_back(*d.magnetic_variation_deg < 0.0 ? "W" : "E");
  } else {
    f.insert(f.end(), 2, "");
  }
  f.push_back(d.valid ? "A" : "N");
  return Frame(talker, "RMC", f);
}

std::string EncodeGga(const GgaData& d, const std::string& talker) {
  LOOKOUT_CHECK(d.quality >= 0 && d.quality <= 8) << "GGA quality " << d.quality;
  std::vector<std::string> f = {Time(d.utc)};
  Position(d.position, &f);
  f.push_back(std::to_string(d.quality));
  f.push_back(d.satellites ? std::to_string(*d.satellites) : "");
  f.push_back(d.hdop ? Fixed(*d.hdop, 1) : "");
  f.push_back(d.altitude_m ? Fixed(*d.altitude_m, 1) : "");
  f.push_back(d.altitude_m ? "M" : "");
  f.insert(f.end(), {"", "", "", ""});  // geoid separation and unit, DGPS age and station
  return Frame(talker, "GGA", f);
}

std::string EncodeVtg(const VtgData& d, const std::string& talker) {
  return Frame(talker, "VTG",
               {Angle(d.cog_deg), d.cog_deg ? "T" : "", Angle(d.cog_magnetic_deg),
                d.cog_magnetic_deg ? "M" : "", Speed(d.sog_kn), d.sog_kn ? "N" : "",
                Speed(d.sog_kn, kKmPerNm), d.sog_kn ? "K" : "", d.valid ? "A" : "N"});
}

std::string EncodeHdt(const HdtData& d, const std::string& talker) {
  return Frame(talker, "HDT", {Angle(d.heading_deg), "T"});
}

std::string EncodeRot(const RotData& d, const std::string& talker) {
  std::string rate;
  if (d.rot_deg_per_min) {
    LOOKOUT_CHECK(std::isfinite(*d.rot_deg_per_min) && std::abs(*d.rot_deg_per_min) <= 3600.0)
        << "rate of turn " << *d.rot_deg_per_min << " deg/min";
    rate = Fixed(*d.rot_deg_per_min, 2);
    if (rate == "-0.00") rate = "0.00";
  }
  return Frame(talker, "ROT", {rate, d.valid ? "A" : "V"});
}

}  // namespace lookout
