#include "core/nav/nmea_fields.h"

#include "core/util/number_text.h"

#include <cmath>
#include <cstdio>

namespace lookout {
namespace {

std::string Quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

std::string Format(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

bool AllDigits(std::string_view text) {
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

}  // namespace

std::string_view NmeaFields::Trimmed(int field) const {
  std::string_view text = sentence_.field(field);
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

void NmeaFields::Fail(NmeaError error, int field, const char* what, const std::string& detail) {
  if (failed()) return;
  error_ = error;
  message_ = sentence_.address() + " field " + std::to_string(field) + " (" + what + "): " + detail;
}

void NmeaFields::Missing(int field, const char* what) {
  Fail(NmeaError::kBadField, field, what, "empty, but the sentence needs it");
}

std::optional<double> NmeaFields::Number(int field, const char* what, double min, double max) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return std::nullopt;
  double value = 0.0;
  // from_chars reads "nan" and "inf": a number here must be finite.
  if (!ParseWhole(text, &value) || !std::isfinite(value)) {
    Fail(NmeaError::kNotANumber, field, what, Quoted(text) + " is not a finite number");
    return std::nullopt;
  }
  if (value < min || value > max) {
    Fail(NmeaError::kOutOfRange, field, what,
         Quoted(text) + " is outside " + Format(min) + ".." + Format(max));
    return std::nullopt;
  }
  return value;
}

std::optional<int> NmeaFields::Integer(int field, const char* what, int min, int max) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return std::nullopt;
  int value = 0;
  if (!ParseWhole(text, &value)) {
    Fail(NmeaError::kNotANumber, field, what, Quoted(text) + " is not a whole number");
    return std::nullopt;
  }
  if (value < min || value > max) {
    Fail(NmeaError::kOutOfRange, field, what,
         Quoted(text) + " is outside " + std::to_string(min) + ".." + std::to_string(max));
    return std::nullopt;
  }
  return value;
}

std::optional<double> NmeaFields::Angle(int field, const char* what) {
  const std::optional<double> deg = Number(field, what, 0.0, 360.0);
  if (!deg) return deg;
  return WrapDeg360(*deg);
}

char NmeaFields::Letter(int field, const char* what, std::string_view allowed) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return 0;
  if (text.size() != 1 || allowed.find(text[0]) == std::string_view::npos) {
    std::string choices;
    for (char c : allowed) choices += choices.empty() ? std::string(1, c) : std::string(", ") + c;
    Fail(NmeaError::kBadField, field, what, Quoted(text) + " is not one of " + choices);
    return 0;
  }
  return text[0];
}

void NmeaFields::Unit(int field, const char* what, char expected) {
  Letter(field, what, std::string_view(&expected, 1));
}

// ddmm.mmm (latitude) or dddmm.mmm (longitude): the last two whole digits and the fraction are
// minutes, those before them degrees. Read from the text so no rounding enters.
std::optional<double> NmeaFields::Coordinate(int field, const char* what, double max_deg) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return std::nullopt;
  const size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  const std::string_view fraction =
      dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
  if (whole.size() < 2 || !AllDigits(whole) || !AllDigits(fraction)) {
    Fail(NmeaError::kNotANumber, field, what, Quoted(text) + " is not degrees and minutes");
    return std::nullopt;
  }
  int degrees = 0;
  if (whole.size() > 2) ParseWhole(whole.substr(0, whole.size() - 2), &degrees);
  double minutes = 0.0;
  ParseWhole(text.substr(whole.size() - 2), &minutes);
  const double value = degrees + minutes / 60.0;
  if (minutes >= 60.0 || value > max_deg) {
    Fail(NmeaError::kOutOfRange, field, what,
         Quoted(text) + " is " + Format(value) + " degrees, beyond " + Format(max_deg));
    return std::nullopt;
  }
  return value;
}

std::optional<LatLon> NmeaFields::Position(int first) {
  const std::optional<double> lat = Coordinate(first, "latitude", 90.0);
  const char ns = Letter(first + 1, "latitude hemisphere", "NS");
  const std::optional<double> lon = Coordinate(first + 2, "longitude", 180.0);
  const char ew = Letter(first + 3, "longitude hemisphere", "EW");
  if (failed()) return std::nullopt;
  if (!lat && !lon) return std::nullopt;  // no fix: all four fields empty
  if (!lat) Missing(first, "latitude");
  if (!lon) Missing(first + 2, "longitude");
  if (lat && ns == 0) Missing(first + 1, "latitude hemisphere");
  if (lon && ew == 0) Missing(first + 3, "longitude hemisphere");
  if (failed()) return std::nullopt;
  return LatLon{ns == 'S' ? -*lat : *lat, ew == 'W' ? -*lon : *lon};
}

std::optional<UtcTime> NmeaFields::Time(int field) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return std::nullopt;
  UtcTime t;
  const std::string_view fraction = text.size() > 7 ? text.substr(7) : std::string_view();
  const bool digits = text.size() >= 6 && AllDigits(text.substr(0, 6)) &&
                      (text.size() == 6 || text[6] == '.') && AllDigits(fraction);
  if (!digits || !ParseWhole(text.substr(0, 2), &t.hour) ||
      !ParseWhole(text.substr(2, 2), &t.minute) || !ParseWhole(text.substr(4), &t.second)) {
    Fail(NmeaError::kNotANumber, field, "UTC time", Quoted(text) + " is not hhmmss.ss");
    return std::nullopt;
  }
  // A leap second is 60.
  if (t.hour > 23 || t.minute > 59 || t.second >= 61.0) {
    Fail(NmeaError::kOutOfRange, field, "UTC time", Quoted(text) + " is not a time of day");
    return std::nullopt;
  }
  return t;
}

std::optional<UtcDate> NmeaFields::Date(int field) {
  const std::string_view text = Trimmed(field);
  if (failed() || text.empty()) return std::nullopt;
  UtcDate d;
  int yy = 0;
  if (text.size() != 6 || !AllDigits(text) || !ParseWhole(text.substr(0, 2), &d.day) ||
      !ParseWhole(text.substr(2, 2), &d.month) || !ParseWhole(text.substr(4, 2), &yy)) {
    Fail(NmeaError::kNotANumber, field, "date", Quoted(text) + " is not ddmmyy");
    return std::nullopt;
  }
  if (d.day < 1 || d.day > 31 || d.month < 1 || d.month > 12) {
    Fail(NmeaError::kOutOfRange, field, "date", Quoted(text) + " is not a date");
    return std::nullopt;
  }
  // Two-digit years: GPS began in 1980.
  d.year = yy >= 80 ? 1900 + yy : 2000 + yy;
  return d;
}

std::optional<double> NmeaFields::EastWest(int value_field, int letter_field, const char* what,
                                           double max) {
  const std::optional<double> value = Number(value_field, what, 0.0, max);
  const char letter = Letter(letter_field, what, "EW");
  if (failed() || !value) return std::nullopt;
  if (letter == 0) {
    Missing(letter_field, what);
    return std::nullopt;
  }
  return letter == 'W' ? -*value : *value;
}

std::string NmeaFields::Text(int field) const {
  std::string_view text = sentence_.field(field);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return std::string(text);
}

}  // namespace lookout
