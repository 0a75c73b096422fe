#include "core/nav/target_sentences.h"

#include "core/nav/angles.h"
#include "core/nav/nmea_sentence.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace lookout {
namespace {

constexpr size_t kMaxNameChars = 20;  // what OpenCPN keeps of a TTM/TLL name

std::string Fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string TwoDigits(int number) {
  char text[16];
  std::snprintf(text, sizeof(text), "%02d", number);
  return text;
}

std::string Optional(const std::optional<double>& value, int decimals) {
  if (!value || !std::isfinite(*value)) return "";
  return Fixed(*value, decimals);
}

// Degrees as "045.0", wrapped after rounding so 359.96 is "000.0", not "360.0".
std::string Angle(double deg) {
  double rounded = std::round(WrapDeg360(deg) * 10.0) / 10.0;
  if (rounded >= 360.0) rounded = 0.0;
  char text[16];
  std::snprintf(text, sizeof(text), "%05.1f", rounded);
  return text;
}

std::string OptionalAngle(const std::optional<double>& deg) {
  if (!deg || !std::isfinite(*deg)) return "";
  return Angle(*deg);
}

// hhmmss.ss, rounded to the hundredth as a whole so 59.999 s does not print as "60.00".
std::string UtcField(const std::optional<UtcTime>& utc) {
  if (!utc || !std::isfinite(utc->SecondsOfDay())) return "";
  constexpr long long kDayCs = 8640000;
  long long cs = std::llround(utc->SecondsOfDay() * 100.0) % kDayCs;
  if (cs < 0) cs += kDayCs;
  char text[16];
  std::snprintf(text, sizeof(text), "%02lld%02lld%02lld.%02lld", cs / 360000, cs / 6000 % 60,
                cs / 100 % 60, cs % 100);
  return text;
}

std::string StatusLetter(TargetStatus status) {
  switch (status) {
    case TargetStatus::kQuery:
      return "Q";
    case TargetStatus::kLost:
      return "L";
    case TargetStatus::kTracking:
      break;
  }
  return "T";
}

std::string AcquisitionLetter(TargetAcquisition acquisition) {
  switch (acquisition) {
    case TargetAcquisition::kManual:
      return "M";
    case TargetAcquisition::kReported:
      return "R";
    case TargetAcquisition::kAutomatic:
      break;
  }
  return "A";
}

// IEC 61162-1 §6.1 reserves these; they may not appear in a field.
bool IsReserved(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte < 0x20 || byte > 0x7E || c == '$' || c == '!' || c == '*' || c == ',' || c == '\\' ||
         c == '^' || c == '~';
}

// Joins the fields with the name put at `name_index`, cut so the sentence with its checksum
// and <CR><LF> stays within kNmeaMaxChars.
std::string Frame(const std::string& address, std::vector<std::string> fields, size_t name_index,
                  const std::string& name) {
  std::string clean = name;
  std::replace_if(clean.begin(), clean.end(), IsReserved, '_');
  std::string body = address;
  for (const std::string& f : fields) body += "," + f;
  const size_t fixed_chars = 1 + body.size() + 3 + 2;  // '$', body, "*hh", <CR><LF>
  LOOKOUT_CHECK_LE(fixed_chars, static_cast<size_t>(kNmeaMaxChars)) << address << " fields";
  const size_t room = static_cast<size_t>(kNmeaMaxChars) - fixed_chars;
  fields[name_index] = clean.substr(0, std::min(kMaxNameChars, room));
  body = address;
  for (const std::string& f : fields) body += "," + f;
  return FrameNmeaSentence('$', body);
}

}  // namespace

void TargetSentenceOptions::Check() const {
  const bool ok = talker.size() == 2 && std::all_of(talker.begin(), talker.end(), [](char c) {
                    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
                  });
  LOOKOUT_CHECK(ok) << "target sentence talker must be two upper-case letters or digits, got \""
                    << talker << "\"";
}

std::string EncodeTtm(const TtmData& t, const TargetSentenceOptions& options) {
  options.Check();
  LOOKOUT_CHECK(t.number >= 0 && t.number <= 99) << "TTM target number " << t.number;
  LOOKOUT_CHECK(std::isfinite(t.distance_nm) && t.distance_nm >= 0.0 && t.distance_nm < 999.995)
      << "TTM distance " << t.distance_nm << " NM";
  LOOKOUT_CHECK(std::isfinite(t.bearing_deg)) << "TTM bearing " << t.bearing_deg;
  const bool speed_fits =
      !t.speed_kn || !std::isfinite(*t.speed_kn) || (*t.speed_kn >= 0.0 && *t.speed_kn < 999.95);
  LOOKOUT_CHECK(speed_fits) << "TTM speed " << *t.speed_kn << " kn";
  const bool cpa_fits =
      !t.cpa_nm || !std::isfinite(*t.cpa_nm) || (*t.cpa_nm >= 0.0 && *t.cpa_nm < 999.995);
  LOOKOUT_CHECK(cpa_fits) << "TTM CPA " << *t.cpa_nm << " NM";
  // A TCPA of days (targets on parallel courses) says nothing: left empty.
  std::optional<double> tcpa_min = t.tcpa_min;
  if (tcpa_min && std::abs(*tcpa_min) >= 9999.95) tcpa_min.reset();

  // IEC 61162-1 TTM fields 1-15; the name (11) is put in by Frame().
  std::vector<std::string> fields = {
      TwoDigits(t.number),
      Fixed(t.distance_nm, 2),
      Angle(t.bearing_deg),
      t.bearing_true ? "T" : "R",
      Optional(t.speed_kn, 1),
      OptionalAngle(t.course_deg),
      t.course_true ? "T" : "R",
      Optional(t.cpa_nm, 2),
      Optional(tcpa_min, 1),
      "N",  // distances in nautical miles, speeds in knots
      "",
      StatusLetter(t.status),
      t.reference_target ? "R" : "",
      UtcField(t.utc),
      AcquisitionLetter(t.acquisition),
  };
  return Frame(options.talker + "TTM", std::move(fields), 10, t.name);
}

namespace {

// ddmm.mmmm (3 degree digits for longitude) and the hemisphere, from 1/10000 minutes.
std::pair<std::string, std::string> Coordinate(double deg, int degree_digits, char positive,
                                               char negative) {
  const long long units = std::llround(std::abs(deg) * 600000.0);
  char text[24];
  std::snprintf(text, sizeof(text), "%0*lld%02lld.%04lld", degree_digits, units / 600000,
                units % 600000 / 10000, units % 10000);
  return {text, std::string(1, deg < 0.0 ? negative : positive)};
}

}  // namespace

std::string EncodeTll(const TllData& t, const TargetSentenceOptions& options) {
  options.Check();
  LOOKOUT_CHECK(t.number >= 0 && t.number <= 99) << "TLL target number " << t.number;
  LOOKOUT_CHECK(std::isfinite(t.position.lat_deg) && std::abs(t.position.lat_deg) <= 90.0)
      << "TLL latitude " << t.position.lat_deg;
  LOOKOUT_CHECK(std::isfinite(t.position.lon_deg) && std::abs(t.position.lon_deg) <= 180.0)
      << "TLL longitude " << t.position.lon_deg;
  const auto [lat, ns] = Coordinate(t.position.lat_deg, 2, 'N', 'S');
  const auto [lon, ew] = Coordinate(t.position.lon_deg, 3, 'E', 'W');
  // IEC 61162-1 TLL fields 1-9; the name (6) is put in by Frame().
  std::vector<std::string> fields = {
      TwoDigits(t.number),           lat, ns, lon, ew, "", UtcField(t.utc), StatusLetter(t.status),
      t.reference_target ? "R" : "",
  };
  return Frame(options.talker + "TLL", std::move(fields), 5, t.name);
}

TtmData DroppedTargetTtm(int number, const std::string& name, const std::optional<UtcTime>& utc) {
  TtmData t;
  t.number = number;
  t.name = name;
  t.status = TargetStatus::kLost;
  t.utc = utc;
  return t;
}

}  // namespace lookout
