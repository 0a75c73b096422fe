#include "core/nav/ais.h"

#include <cmath>
#include <vector>

namespace lookout {
namespace {

// The message's bits, read MSB first from the 6-bit values. Bits past the end read as 0: a
// message shorter than its layout is caught by the per-type minimum lengths below.
class AisBits {
 public:
  AisBits(std::vector<uint8_t> sextets, int fill_bits)
      : sextets_(std::move(sextets)), size_(static_cast<int>(sextets_.size()) * 6 - fill_bits) {}
  int size() const { return size_; }
  uint32_t Unsigned(int start, int length) const {
    uint32_t value = 0;
    for (int i = start; i < start + length; ++i) value = (value << 1) | Bit(i);
    return value;
  }
  int32_t Signed(int start, int length) const {
    const uint32_t value = Unsigned(start, length);
    const uint32_t sign = 1u << (length - 1);
    return static_cast<int32_t>(value ^ sign) - static_cast<int32_t>(sign);
  }
  bool Flag(int bit) const { return Bit(bit) != 0; }
  // `chars` characters of 6-bit ASCII (Annex 8 Table 47); '@' ends the text, trailing spaces
  // are padding. Empty text (not available) gives nothing.
  std::optional<std::string> Text(int start, int chars) const {
    std::string text;
    for (int i = 0; i < chars; ++i) {
      const uint32_t v = Unsigned(start + 6 * i, 6);
      if (v == 0) break;
      text += static_cast<char>(v < 32 ? v + 64 : v);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    if (text.empty()) return std::nullopt;
    return text;
  }

 private:
  uint32_t Bit(int i) const {
    if (i < 0 || i >= size_) return 0;
    return (sextets_[static_cast<size_t>(i / 6)] >> (5 - i % 6)) & 1u;
  }
  std::vector<uint8_t> sextets_;
  int size_;
};

std::optional<LatLon> Position(const AisBits& bits, int lon_start, int lat_start) {
  // 1/10000 minute; 181 and 91 degrees mean not available.
  const double lon_deg = bits.Signed(lon_start, 28) / 600000.0;
  const double lat_deg = bits.Signed(lat_start, 27) / 600000.0;
  if (std::abs(lon_deg) > 180.0 || std::abs(lat_deg) > 90.0) return std::nullopt;
  return LatLon{lat_deg, lon_deg};
}

std::optional<double> Sog(uint32_t raw) {
  if (raw == 1023) return std::nullopt;
  return raw / 10.0;
}

std::optional<double> Cog(uint32_t raw) {
  if (raw >= 3600) return std::nullopt;
  return raw / 10.0;
}

std::optional<double> Heading(uint32_t raw) {
  if (raw >= 360) return std::nullopt;  // 511: not available
  return static_cast<double>(raw);
}

std::optional<int> UtcSecond(uint32_t raw) {
  if (raw >= 60) return std::nullopt;
  return static_cast<int>(raw);
}

std::optional<AisDimensions> Dimensions(const AisBits& bits, int start) {
  AisDimensions d;
  d.to_bow_m = static_cast<int>(bits.Unsigned(start, 9));
  d.to_stern_m = static_cast<int>(bits.Unsigned(start + 9, 9));
  d.to_port_m = static_cast<int>(bits.Unsigned(start + 18, 6));
  d.to_starboard_m = static_cast<int>(bits.Unsigned(start + 24, 6));
  if (d.length_m() == 0 && d.beam_m() == 0) return std::nullopt;
  return d;
}

std::optional<int> ShipType(uint32_t raw) {
  if (raw == 0) return std::nullopt;
  return static_cast<int>(raw);
}

// Messages 1, 2, 3: the class A position report (Annex 8 Table 45).
void DecodeClassAPosition(const AisBits& bits, AisMessage* m) {
  AisPositionReport& p = m->position.emplace();
  const uint32_t status = bits.Unsigned(38, 4);
  if (status != 15) p.nav_status = static_cast<int>(status);
  p.rot_indicator = bits.Signed(42, 8);
  if (std::abs(p.rot_indicator) <= 126) {
    const double root = p.rot_indicator / 4.733;
    p.rot_deg_per_min = std::copysign(root * root, root);
  }
  p.sog_kn = Sog(bits.Unsigned(50, 10));
  p.position_accurate = bits.Flag(60);
  p.position = Position(bits, 61, 89);
  p.cog_deg = Cog(bits.Unsigned(116, 12));
  p.heading_deg = Heading(bits.Unsigned(128, 9));
  p.utc_second = UtcSecond(bits.Unsigned(137, 6));
  p.raim = bits.Flag(148);
}

// Messages 18 and 19 share the class B position layout up to bit 139.
void DecodeClassBPosition(const AisBits& bits, int raim_bit, AisMessage* m) {
  AisPositionReport& p = m->position.emplace();
  p.class_b = true;
  p.sog_kn = Sog(bits.Unsigned(46, 10));
  p.position_accurate = bits.Flag(56);
  p.position = Position(bits, 57, 85);
  p.cog_deg = Cog(bits.Unsigned(112, 12));
  p.heading_deg = Heading(bits.Unsigned(124, 9));
  p.utc_second = UtcSecond(bits.Unsigned(133, 6));
  p.raim = bits.Flag(raim_bit);
}

// Message 5: static and voyage related data (Annex 8 Table 48).
void DecodeStaticVoyage(const AisBits& bits, AisMessage* m) {
  AisStaticData& s = m->static_data.emplace();
  const uint32_t imo = bits.Unsigned(40, 30);
  if (imo != 0) s.imo_number = static_cast<int>(imo);
  s.callsign = bits.Text(70, 7);
  s.name = bits.Text(112, 20);
  s.ship_type = ShipType(bits.Unsigned(232, 8));
  s.dimensions = Dimensions(bits, 240);
  const uint32_t draught = bits.Unsigned(294, 8);
  if (draught != 0) s.draught_m = draught / 10.0;
  s.destination = bits.Text(302, 20);
}

// Message 19: the class B position and the static data of message 5 without the voyage.
void DecodeExtendedClassB(const AisBits& bits, AisMessage* m) {
  DecodeClassBPosition(bits, 305, m);
  AisStaticData& s = m->static_data.emplace();
  s.name = bits.Text(143, 20);
  s.ship_type = ShipType(bits.Unsigned(263, 8));
  s.dimensions = Dimensions(bits, 271);
}

// Message 24: part A the name; part B type, vendor, call sign and dimensions, where an
// auxiliary craft (MMSI 98xxxxxxx) puts its mother ship's MMSI instead.
void DecodeClassBStatic(const AisBits& bits, AisMessage* m) {
  AisStaticData& s = m->static_data.emplace();
  s.part = static_cast<int>(bits.Unsigned(38, 2));
  if (*s.part == 0) {
    s.name = bits.Text(40, 20);
    return;
  }
  s.ship_type = ShipType(bits.Unsigned(40, 8));
  s.callsign = bits.Text(90, 7);
  if (m->mmsi / 10000000 == 98) {
    s.mothership_mmsi = bits.Unsigned(132, 30);
  } else {
    s.dimensions = Dimensions(bits, 132);
  }
}

// The shortest length of each decoded type that holds every field read (some stations send
// message 5 in 420 bits rather than 424, and class A reports of 163 bits).
int MinimumBits(int type, int part) {
  switch (type) {
    case 1:
    case 2:
    case 3:
      return 149;
    case 5:
      return 420;
    case 18:
      return 148;
    case 19:
      return 306;
    case 24:
      return part == 0 ? 160 : 162;
    default:
      return 38;
  }
}

AisDecoded PayloadError(std::string message) {
  AisDecoded result;
  result.error = NmeaError::kBadAisPayload;
  result.message = std::move(message);
  return result;
}

}  // namespace

AisDecoded DecodeAisPayload(std::string_view payload, int fill_bits) {
  if (fill_bits < 0 || fill_bits > 5) {
    return PayloadError("fill bits " + std::to_string(fill_bits) + " are outside 0..5");
  }
  std::vector<uint8_t> sextets;
  sextets.reserve(payload.size());
  for (size_t i = 0; i < payload.size(); ++i) {
    // 6-bit armouring (Annex 8 Table 44): '0'..'W' are 0..39, '`'..'w' are 40..63.
    const char c = payload[i];
    if (c >= '0' && c <= 'W') {
      sextets.push_back(static_cast<uint8_t>(c - '0'));
    } else if (c >= '`' && c <= 'w') {
      sextets.push_back(static_cast<uint8_t>(c - '0' - 8));
    } else {
      return PayloadError("character '" + std::string(1, c) + "' at " + std::to_string(i + 1) +
                          " of the payload is not 6-bit armouring");
    }
  }
  const AisBits bits(std::move(sextets), fill_bits);
  if (bits.size() < 38) {
    return PayloadError("payload of " + std::to_string(bits.size()) +
                        " bits is shorter than a message header (38)");
  }
  AisDecoded result;
  AisMessage& m = result.ais.emplace();
  m.type = static_cast<int>(bits.Unsigned(0, 6));
  m.repeat = static_cast<int>(bits.Unsigned(6, 2));
  m.mmsi = bits.Unsigned(8, 30);
  // Found by fuzzing (tests/fuzz): a damaged payload that passed the checksum gave message
  // ids and MMSIs no station sends, counted as good messages of an unknown type.
  if (m.type < 1 || m.type > 27) {
    return PayloadError("message id " + std::to_string(m.type) +
                        " is not an AIS message (ITU-R M.1371: 1..27)");
  }
  if (m.mmsi > 999999999u) {
    return PayloadError("MMSI " + std::to_string(m.mmsi) + " has more than 9 digits");
  }
  const int part = m.type == 24 ? static_cast<int>(bits.Unsigned(38, 2)) : 0;
  const bool known = (m.type >= 1 && m.type <= 3) || m.type == 5 || m.type == 18 || m.type == 19 ||
                     (m.type == 24 && part <= 1);
  if (!known) {
    result.unknown_type = true;
    return result;
  }
  const int minimum = MinimumBits(m.type, part);
  if (bits.size() < minimum) {
    return PayloadError("message " + std::to_string(m.type) + " from MMSI " +
                        std::to_string(m.mmsi) + " has " + std::to_string(bits.size()) +
                        " bits, fewer than its " + std::to_string(minimum));
  }
  switch (m.type) {
    case 5:
      DecodeStaticVoyage(bits, &m);
      break;
    case 18:
      DecodeClassBPosition(bits, 147, &m);
      break;
    case 19:
      DecodeExtendedClassB(bits, &m);
      break;
    case 24:
      DecodeClassBStatic(bits, &m);
      break;
    default:
      DecodeClassAPosition(bits, &m);
  }
  return result;
}

int AisDecoder::ExpireBefore(double time_s, std::string* lost_message) {
  int lost = 0;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.time_s < time_s) {
      lost += it->second.received;
      *lost_message = "AIS message " + it->first + ": fragment " +
                      std::to_string(it->second.received + 1) + " of " +
                      std::to_string(it->second.count) + " never came";
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  return lost;
}

AisDecoded AisDecoder::Add(const NmeaSentence& sentence, double receive_time_s) {
  AisDecoded result;
  const std::string address = sentence.address();
  auto fail = [&](NmeaError error, const std::string& what) {
    result.error = error;
    result.message = address + ": " + what;
    return result;
  };
  if (sentence.formatter != "VDM" && sentence.formatter != "VDO") {
    return fail(NmeaError::kUnknownSentence, "not an AIS VDM or VDO sentence");
  }
  // VDM: 1 fragment count, 2 fragment number, 3 sequential message id, 4 channel, 5 payload,
  // 6 fill bits.
  if (sentence.fields.size() != 6) {
    return fail(NmeaError::kWrongFieldCount,
                "has " + std::to_string(sentence.fields.size()) + " fields, expected 6");
  }
  const std::string_view count_text = sentence.field(1);
  const std::string_view number_text = sentence.field(2);
  const std::string_view fill_text = sentence.field(6);
  const int count = count_text.size() == 1 ? count_text[0] - '0' : -1;
  const int number = number_text.size() == 1 ? number_text[0] - '0' : -1;
  const int fill_bits = fill_text.empty() ? 0 : fill_text.size() == 1 ? fill_text[0] - '0' : -1;
  if (count < 1 || count > 9) {
    return fail(NmeaError::kBadField,
                "field 1 (fragment count) \"" + std::string(count_text) + "\" is not 1..9");
  }
  if (number < 1 || number > count) {
    return fail(NmeaError::kBadField, "field 2 (fragment number) \"" + std::string(number_text) +
                                          "\" is not 1.." + std::to_string(count));
  }
  if (fill_bits < 0 || fill_bits > 5) {
    return fail(NmeaError::kBadField,
                "field 6 (fill bits) \"" + std::string(fill_text) + "\" is not 0..5");
  }
  const std::string_view channel = sentence.field(4);
  const std::string_view payload = sentence.field(5);

  result.fragments_lost = ExpireBefore(receive_time_s - kFragmentTimeoutS, &result.lost_message);
  std::string complete_payload;
  if (count == 1) {
    complete_payload = std::string(payload);
  } else {
    const std::string key = std::string(sentence.formatter) + " " + std::string(sentence.field(3)) +
                            " on channel " +
                            (channel.empty() ? std::string("-") : std::string(channel));
    auto it = pending_.find(key);
    if (number == 1) {
      if (it != pending_.end()) {
        result.fragments_lost += it->second.received;
        result.lost_message = "AIS message " + key + ": fragment " +
                              std::to_string(it->second.received + 1) + " of " +
                              std::to_string(it->second.count) + " missing";
      }
      pending_[key] = Pending{count, 1, std::string(payload), receive_time_s};
      return result;
    }
    if (it == pending_.end() || it->second.count != count || it->second.received != number - 1) {
      const int kept = it == pending_.end() ? 0 : it->second.received;
      const int expected = it == pending_.end() ? 1 : it->second.received + 1;
      if (it != pending_.end()) pending_.erase(it);
      result.fragments_lost += kept + 1;
      result.error = NmeaError::kAisFragmentLost;
      result.message = "AIS message " + key + ": fragment " + std::to_string(number) + " of " +
                       std::to_string(count) + " came without fragment " +
                       std::to_string(expected) + "; " + std::to_string(kept + 1) +
                       " fragment(s) discarded";
      result.lost_message = result.message;
      return result;
    }
    it->second.payload += payload;
    it->second.received = number;
    it->second.time_s = receive_time_s;
    if (number < count) return result;
    complete_payload = std::move(it->second.payload);
    pending_.erase(it);
  }

  AisDecoded decoded = DecodeAisPayload(complete_payload, fill_bits);
  decoded.fragments_lost = result.fragments_lost;
  decoded.lost_message = std::move(result.lost_message);
  if (!decoded.ok()) {
    decoded.message = address + ": " + decoded.message;
    return decoded;
  }
  decoded.ais->own_ship = sentence.formatter == "VDO";
  decoded.ais->channel = channel.size() == 1 ? channel[0] : 0;
  return decoded;
}

}  // namespace lookout
