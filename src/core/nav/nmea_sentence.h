#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lookout {

// IEC 61162-1 §5.3: at most 82 characters from the start delimiter to <CR><LF> inclusive.
inline constexpr int kNmeaMaxChars = 82;
// Longer lines are still accepted up to this (and counted as long), as OpenCPN does: some
// multiplexers and AIS receivers exceed 82. Anything longer is rejected.
inline constexpr int kNmeaMaxAcceptedChars = 128;

// What was wrong with a received sentence. Outside input never throws: every failure is one of
// these, with a message naming the sentence, the field and the value (GUIDE §6).
enum class NmeaError {
  kNone = 0,
  kTooLong,           // over kNmeaMaxAcceptedChars
  kNotPrintable,      // control characters or bytes above 0x7E: binary garbage
  kNoStartDelimiter,  // does not begin with '$' or '!'
  kTruncated,         // no "*hh" checksum at the end: cut off, or sent without one
  kBadChecksum,       // checksum not two hex digits, or not the XOR of the sentence
  kBadAddress,        // address field not a talker and a formatter ("GPRMC") or proprietary
  kWrongFieldCount,   // more or fewer fields than the sentence has
  kNotANumber,        // a numeric field that is not a finite number ("NaN", "12a")
  kOutOfRange,        // a value outside its field's range (latitude 95)
  kBadField,          // a letter or code the standard does not allow there ("X" for N/S)
  kUnknownSentence,   // well formed, but not a sentence decoded here
  kBadAisPayload,     // AIS: bad 6-bit character, fill bits, or a message too short
  kAisFragmentLost,   // AIS: a fragment of a multi-sentence message is missing
};

// "bad checksum", "too long", ...: for status lines and logs.
const char* NmeaErrorName(NmeaError error);

// One framed sentence: "$GPRMC,123519,A,...*6A" is start '$', talker "GP", formatter "RMC"
// and the fields after the address. Proprietary sentences ("$PGRME") have talker "P".
struct NmeaSentence {
  char start = '$';  // '$' for parametric sentences, '!' for encapsulation (AIS)
  std::string talker;
  std::string formatter;
  std::vector<std::string> fields;  // fields[0] is field 1 of IEC 61162-1's tables
  bool long_line = false;           // over kNmeaMaxChars but accepted

  // Talker and formatter, "GPRMC": names the sentence in messages and as a data source.
  std::string address() const { return talker + formatter; }
  // Field `number` counted from 1 as the standard does; empty when there is no such field.
  std::string_view field(int number) const;
};

struct NmeaParseResult {
  NmeaError error = NmeaError::kNone;
  std::string message;  // what was wrong, empty when fine
  NmeaSentence sentence;
  bool ok() const { return error == NmeaError::kNone; }
};

// Frames one received line (a trailing <CR><LF> is optional): start delimiter, checksum
// (required: the XOR of the bytes between the delimiter and '*', as two hex digits), address
// and fields. The talker is not checked.
NmeaParseResult ParseNmeaSentence(std::string_view line);

// XOR of all bytes of `body` (the text between the start delimiter and '*').
unsigned NmeaChecksum(std::string_view body);
// "$" + body + "*hh" with the checksum as two upper-case hex digits; no line end.
std::string FrameNmeaSentence(char start, std::string_view body);

}  // namespace lookout
