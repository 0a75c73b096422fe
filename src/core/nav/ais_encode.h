#pragma once

#include "core/nav/ais.h"

#include <string>
#include <vector>

namespace lookout {

// AIS messages into !AIVDM sentences: the inverse of DecodeAisPayload and AisDecoder (same bit
// layouts, ITU-R M.1371-5 Annex 8). The simulator gives its ships AIS with it (issue 18).

// A message's bits in 6-bit armouring (Annex 8 Table 44) and the unused bits of its last
// sextet.
struct AisPayload {
  std::string payload;
  int fill_bits = 0;  // 0..5
};

// Encodes message types 1, 2, 3 (message.position, class A), 5 (static_data), 18
// (position, class B) and 24 (static_data with part 0 or 1). A value left empty is sent as
// "not available"; values are rounded to the field's resolution (position 1/10000 minute, SOG
// and COG a tenth, heading whole degrees, ROT through ROT_AIS = 4.733 sqrt(deg/min) unless only
// rot_indicator is set). Text is upper-cased; characters 6-bit ASCII lacks become '?' and long
// text is cut to its field. Fields the decoder does not keep are sent as "not available" or
// default (ETA, EPFD type GPS, class B unit type CS). Throws lookout::Error for another type, a
// type without its part (position or static data), an MMSI over 30 bits or a value out of
// range (latitude 95).
AisPayload EncodeAisMessage(const AisMessage& message);

// The payload as !AIVDM sentences (or !AIVDO with `own_ship`) of at most `max_payload_chars`
// each (60 keeps a sentence within 82 characters): one for a short message, fragments 1..n
// with the sequential message id `sequence_id` (0..9) for a longer one. `channel` 'A', 'B' or
// 0 (none). No line ends.
std::vector<std::string> AisSentences(const AisPayload& payload, char channel, int sequence_id,
                                      bool own_ship = false, int max_payload_chars = 60);

}  // namespace lookout
