#pragma once

#include "core/nav/ais.h"
#include "core/nav/nmea_decode.h"

#include <optional>
#include <string>
#include <string_view>

namespace lookout {

// What one navigation input (a serial port, a UDP port, a log) has received, for its status
// line (issue 18, "Bad input"). Every line that is not blank counts in exactly one of the first
// five counters.
struct NavInputStatus {
  long sentences_ok = 0;        // framed and decoded (AIS fragments included)
  long bad_checksum = 0;        // checksum wrong or not two hex digits
  long too_long = 0;            // over 128 characters
  long malformed = 0;           // garbage, truncated, wrong field count, bad or out-of-range value
  long unknown = 0;             // well formed, but not a sentence Lookout reads
  long long_sentences = 0;      // framed although over 82 characters (not a sixth class)
  long ais_messages = 0;        // complete AIS messages of the types decoded
  long ais_unknown_types = 0;   // complete AIS messages of other types (not errors)
  long ais_fragments_lost = 0;  // fragments discarded: their message could not be completed
  std::string last_error;       // what was wrong with the last bad line, or the last lost message
  double last_error_time_s = 0.0;

  long rejected() const { return bad_checksum + too_long + malformed; }
};

// One received line, decoded.
struct NavLine {
  NmeaDecoded sentence;           // an own-ship or target sentence, or what was wrong
  std::optional<AisMessage> ais;  // an AIS message this line completed
};

// Decodes the lines of one input: NMEA sentences through DecodeNmeaSentence, !AIVDM and !AIVDO
// through the input's own AisDecoder (fragments reassemble per input), and counts everything
// in the input's status. Never throws on what it receives.
class NavDecoder {
 public:
  NavLine Decode(std::string_view line, double receive_time_s);
  const NavInputStatus& status() const { return status_; }
  void Reset();

 private:
  void Count(const NmeaDecoded& result, double time_s);

  AisDecoder ais_;
  NavInputStatus status_;
};

}  // namespace lookout
