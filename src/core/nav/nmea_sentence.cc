#include "core/nav/nmea_sentence.h"

#include <cctype>
#include <cstdio>

namespace lookout {
namespace {

NmeaParseResult Fail(NmeaError error, std::string message) {
  NmeaParseResult result;
  result.error = error;
  result.message = std::move(message);
  return result;
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::string Hex2(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof(text), "%02X", value & 0xFFu);
  return text;
}

// The first characters of a line for messages, so a 10 kB line does not fill the log.
std::string Excerpt(std::string_view line) {
  constexpr size_t kMax = 24;
  std::string text(line.substr(0, kMax));
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) c = '?';
  }
  return line.size() > kMax ? text + "..." : text;
}

bool IsAddressChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

}  // namespace

const char* NmeaErrorName(NmeaError error) {
  switch (error) {
    case NmeaError::kNone:
      return "ok";
    case NmeaError::kTooLong:
      return "too long";
    case NmeaError::kNotPrintable:
      return "not printable";
    case NmeaError::kNoStartDelimiter:
      return "no start delimiter";
    case NmeaError::kTruncated:
      return "truncated";
    case NmeaError::kBadChecksum:
      return "bad checksum";
    case NmeaError::kBadAddress:
      return "bad address";
    case NmeaError::kWrongFieldCount:
      return "wrong field count";
    case NmeaError::kNotANumber:
      return "not a number";
    case NmeaError::kOutOfRange:
      return "out of range";
    case NmeaError::kBadField:
      return "bad field";
    case NmeaError::kUnknownSentence:
      return "unknown sentence";
    case NmeaError::kBadAisPayload:
      return "bad AIS payload";
    case NmeaError::kAisFragmentLost:
      return "AIS fragment lost";
  }
  return "?";
}

std::string_view NmeaSentence::field(int number) const {
  if (number < 1 || number > static_cast<int>(fields.size())) return {};
  return fields[static_cast<size_t>(number - 1)];
}

unsigned NmeaChecksum(std::string_view body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  return sum;
}

std::string FrameNmeaSentence(char start, std::string_view body) {
  std::string text;
  text.reserve(body.size() + 4);
  text += start;
  text += body;
  text += '*';
  text += Hex2(NmeaChecksum(body));
  return text;
}

NmeaParseResult ParseNmeaSentence(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  // Counted as the standard counts: with the <CR><LF> that ends every sentence on the wire.
  const size_t chars = line.size() + 2;
  if (chars > static_cast<size_t>(kNmeaMaxAcceptedChars)) {
    return Fail(NmeaError::kTooLong,
                "line of " + std::to_string(chars) + " characters is longer than the " +
                    std::to_string(kNmeaMaxAcceptedChars) + " accepted (" + Excerpt(line) + ")");
  }
  for (size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if (byte < 0x20 || byte > 0x7E) {
      return Fail(NmeaError::kNotPrintable, "byte 0x" + Hex2(byte) + " at column " +
                                                std::to_string(i + 1) +
                                                " is not printable ASCII (" + Excerpt(line) + ")");
    }
  }
  if (line.empty() || (line[0] != '$' && line[0] != '!')) {
    return Fail(NmeaError::kNoStartDelimiter,
                "does not start with '$' or '!' (" + Excerpt(line) + ")");
  }
  // '*' is reserved (IEC 61162-1 §6.1): its first occurrence is the checksum delimiter.
  const size_t star = line.find('*');
  if (star == std::string_view::npos || line.size() - star - 1 < 2) {
    return Fail(NmeaError::kTruncated,
                "no checksum \"*hh\" at the end: truncated? (" + Excerpt(line) + ")");
  }
  const std::string_view body = line.substr(1, star - 1);
  const std::string_view name = body.substr(0, body.find(','));
  const std::string_view hex = line.substr(star + 1);
  const int high = HexValue(hex[0]);
  const int low = HexValue(hex[1]);
  if (hex.size() != 2 || high < 0 || low < 0) {
    return Fail(NmeaError::kBadChecksum, std::string(name) + ": checksum \"*" +
                                             std::string(hex.substr(0, 8)) +
                                             "\" is not two hex digits at the end of the sentence");
  }
  const unsigned given = static_cast<unsigned>(high * 16 + low);
  const unsigned computed = NmeaChecksum(body);
  if (given != computed) {
    return Fail(NmeaError::kBadChecksum, std::string(name) + ": checksum *" + Hex2(given) +
                                             " does not match the sentence's " + Hex2(computed));
  }

  NmeaParseResult result;
  NmeaSentence& s = result.sentence;
  s.start = line[0];
  s.long_line = chars > static_cast<size_t>(kNmeaMaxChars);
  size_t begin = 0;
  while (true) {
    const size_t comma = body.find(',', begin);
    const size_t end = comma == std::string_view::npos ? body.size() : comma;
    s.fields.emplace_back(body.substr(begin, end - begin));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  const std::string address = std::move(s.fields.front());
  s.fields.erase(s.fields.begin());
  bool address_ok = !address.empty();
  for (char c : address) address_ok = address_ok && IsAddressChar(c);
  // Proprietary: 'P' and a manufacturer's code; otherwise two talker and three formatter
  // characters (IEC 61162-1 §6.2).
  if (address_ok && address[0] == 'P' && address.size() >= 4) {
    s.talker = "P";
    s.formatter = address.substr(1);
  } else if (address_ok && address.size() == 5) {
    s.talker = address.substr(0, 2);
    s.formatter = address.substr(2);
  } else {
    return Fail(NmeaError::kBadAddress,
                "address \"" + address + "\" is not a talker and a sentence formatter");
  }
  return result;
}

}  // namespace lookout
