#pragma once

#include "core/nav/nmea_data.h"
#include "core/nav/nmea_sentence.h"

#include <string>
#include <string_view>
#include <vector>

namespace lookout {

// One sentence decoded into its typed data, or what was wrong with it.
struct NmeaDecoded {
  NmeaError error = NmeaError::kNone;
  std::string message;     // names the sentence, the field and the value; empty when fine
  std::string source;      // the sentence's address, "GPRMC"
  bool long_line = false;  // accepted, but over IEC 61162-1's 82 characters
  NmeaData data;           // monostate unless ok()
  bool ok() const { return error == NmeaError::kNone; }
};

// Decodes a framed sentence: RMC, GGA, GLL, VTG, HDT, HDG, THS, ROT, OSD, ZDA, TTM and TLL,
// any talker. Field counts and value ranges are checked; a status or mode field that marks
// the data invalid is a value (`valid` false), not an error. Other formatters, the AIS VDM and
// VDO among them (AisDecoder reads those), give kUnknownSentence.
NmeaDecoded DecodeNmeaSentence(const NmeaSentence& sentence);

// Frames and decodes one received line.
NmeaDecoded DecodeNmeaLine(std::string_view line);

// The formatters DecodeNmeaSentence reads, "RMC", "GGA", ...
std::vector<std::string> DecodedNmeaFormatters();

}  // namespace lookout
