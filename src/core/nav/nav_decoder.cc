#include "core/nav/nav_decoder.h"

namespace lookout {
namespace {

bool IsBlank(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') return false;
  }
  return true;
}

}  // namespace

void NavDecoder::Reset() {
  ais_.Reset();
  status_ = NavInputStatus{};
}

void NavDecoder::Count(const NmeaDecoded& result, double time_s) {
  if (result.long_line) ++status_.long_sentences;
  switch (result.error) {
    case NmeaError::kNone:
    case NmeaError::kAisFragmentLost:  // the sentence was fine; its message is counted as lost
      ++status_.sentences_ok;
      break;
    case NmeaError::kBadChecksum:
      ++status_.bad_checksum;
      break;
    case NmeaError::kTooLong:
      ++status_.too_long;
      break;
    case NmeaError::kUnknownSentence:
      ++status_.unknown;
      break;
    default:
      ++status_.malformed;
  }
  // Unknown sentences are normal on a busy network: not worth an error line.
  if (!result.ok() && result.error != NmeaError::kUnknownSentence) {
    status_.last_error = std::string(NmeaErrorName(result.error)) + ": " + result.message;
    status_.last_error_time_s = time_s;
  }
}

NavLine NavDecoder::Decode(std::string_view line, double receive_time_s) {
  NavLine out;
  if (IsBlank(line)) return out;
  NmeaParseResult parsed = ParseNmeaSentence(line);
  NmeaDecoded& result = out.sentence;
  if (!parsed.ok()) {
    result.error = parsed.error;
    result.message = std::move(parsed.message);
  } else if (parsed.sentence.start == '!' &&
             (parsed.sentence.formatter == "VDM" || parsed.sentence.formatter == "VDO")) {
    result.source = parsed.sentence.address();
    result.long_line = parsed.sentence.long_line;
    AisDecoded ais = ais_.Add(parsed.sentence, receive_time_s);
    result.error = ais.error;
    result.message = std::move(ais.message);
    if (ais.fragments_lost > 0) {
      status_.ais_fragments_lost += ais.fragments_lost;
      status_.last_error =
          std::string(NmeaErrorName(NmeaError::kAisFragmentLost)) + ": " + ais.lost_message;
      status_.last_error_time_s = receive_time_s;
    }
    if (ais.ok() && ais.ais) {
      ++(ais.unknown_type ? status_.ais_unknown_types : status_.ais_messages);
      out.ais = std::move(ais.ais);
    }
  } else {
    result = DecodeNmeaSentence(parsed.sentence);
  }
  Count(result, receive_time_s);
  return out;
}

}  // namespace lookout
