#pragma once

#include "core/nav/angles.h"
#include "core/nav/nmea_data.h"
#include "core/nav/nmea_sentence.h"

#include <optional>
#include <string>
#include <string_view>

namespace lookout {

// Reads the typed fields of one sentence for the decoders. An empty field is an empty optional
// (or 0 for letters), never an error; a field that is present but wrong records the first
// error, naming the sentence, the field's number and meaning and its text, and every read after
// it gives nothing. Spaces around numbers and letters are ignored (radar_pi pads its TTM).
class NmeaFields {
 public:
  explicit NmeaFields(const NmeaSentence& sentence) : sentence_(sentence) {}

  bool failed() const { return error_ != NmeaError::kNone; }
  NmeaError error() const { return error_; }
  const std::string& message() const { return message_; }

  // A finite number in [min, max].
  std::optional<double> Number(int field, const char* what, double min, double max);
  // A whole number in [min, max].
  std::optional<int> Integer(int field, const char* what, int min, int max);
  // Degrees in [0, 360]; 360 (some gyros send it) becomes 0.
  std::optional<double> Angle(int field, const char* what);
  // One of the `allowed` letters; 0 when empty.
  char Letter(int field, const char* what, std::string_view allowed);
  // A unit or reference letter that must be `expected` when present ("T" after a heading).
  void Unit(int field, const char* what, char expected);
  // Latitude ddmm.mm, N/S, longitude dddmm.mm, E/W in fields first .. first + 3.
  std::optional<LatLon> Position(int first);
  // UTC hhmmss.ss.
  std::optional<UtcTime> Time(int field);
  // Date ddmmyy.
  std::optional<UtcDate> Date(int field);
  // A magnitude up to `max` and its E/W letter: east positive (variation, deviation).
  std::optional<double> EastWest(int value_field, int letter_field, const char* what, double max);
  // A text field as sent, without trailing spaces.
  std::string Text(int field) const;
  // Records that a field the sentence needs is empty.
  void Missing(int field, const char* what);

 private:
  std::string_view Trimmed(int field) const;
  void Fail(NmeaError error, int field, const char* what, const std::string& detail);
  std::optional<double> Coordinate(int field, const char* what, double max_deg);

  const NmeaSentence& sentence_;
  NmeaError error_ = NmeaError::kNone;
  std::string message_;
};

}  // namespace lookout
