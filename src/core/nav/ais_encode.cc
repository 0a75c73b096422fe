#include "core/nav/ais_encode.h"

#include "core/util/check.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace lookout {
namespace {

// The message's bits, written MSB first; the reverse of ais.cc's AisBits.
class BitWriter {
 public:
  void Unsigned(uint32_t value, int length) {
    for (int i = length - 1; i >= 0; --i) bits_.push_back(static_cast<uint8_t>((value >> i) & 1u));
  }
  void Signed(int32_t value, int length) {
    Unsigned(static_cast<uint32_t>(value) & ((length >= 32 ? 0u : (1u << length)) - 1u), length);
  }
  void Flag(bool value) { Unsigned(value ? 1u : 0u, 1); }
  // `chars` characters of 6-bit ASCII, padded with '@' (Annex 8 Table 47: "not available" for
  // an empty text, and the end of a shorter one).
  void Text(const std::optional<std::string>& text, int chars) {
    const std::string s = text.value_or("");
    for (int i = 0; i < chars; ++i) {
      uint32_t v = 0;  // '@'
      if (i < static_cast<int>(s.size())) {
        char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
        if (c < 32 || c > 95) c = '?';
        v = static_cast<uint32_t>(c >= 64 ? c - 64 : c);
      }
      Unsigned(v, 6);
    }
  }
  int size() const { return static_cast<int>(bits_.size()); }

  AisPayload Armour() const {
    AisPayload out;
    out.fill_bits = (6 - size() % 6) % 6;
    std::vector<uint8_t> bits = bits_;
    bits.resize(bits.size() + static_cast<size_t>(out.fill_bits), 0);
    for (size_t i = 0; i < bits.size(); i += 6) {
      int v = 0;
      for (size_t j = 0; j < 6; ++j) v = v * 2 + bits[i + j];
      // 0..39 are '0'..'W', 40..63 are '`'..'w'.
      out.payload += static_cast<char>(v < 40 ? v + 48 : v + 56);
    }
    return out;
  }

 private:
  std::vector<uint8_t> bits_;
};

void Header(const AisMessage& m, BitWriter* w) {
  LOOKOUT_CHECK(m.repeat >= 0 && m.repeat <= 3) << "AIS repeat indicator " << m.repeat;
  LOOKOUT_CHECK(m.mmsi < (1u << 30)) << "AIS MMSI " << m.mmsi << " does not fit 30 bits";
  w->Unsigned(static_cast<uint32_t>(m.type), 6);
  w->Unsigned(static_cast<uint32_t>(m.repeat), 2);
  w->Unsigned(m.mmsi, 30);
}

void Position(const std::optional<LatLon>& p, BitWriter* w) {
  // Longitude then latitude, 1/10000 minute; 181 and 91 degrees: not available.
  double lon = 181.0, lat = 91.0;
  if (p) {
    LOOKOUT_CHECK(std::isfinite(p->lat_deg) && std::abs(p->lat_deg) <= 90.0)
        << "AIS latitude " << p->lat_deg;
    LOOKOUT_CHECK(std::isfinite(p->lon_deg) && std::abs(p->lon_deg) <= 180.0)
        << "AIS longitude " << p->lon_deg;
    lon = p->lon_deg;
    lat = p->lat_deg;
  }
  w->Signed(static_cast<int32_t>(std::lround(lon * 600000.0)), 28);
  w->Signed(static_cast<int32_t>(std::lround(lat * 600000.0)), 27);
}

uint32_t Sog(const std::optional<double>& sog_kn) {
  if (!sog_kn) return 1023;
  LOOKOUT_CHECK(std::isfinite(*sog_kn) && *sog_kn >= 0.0) << "AIS SOG " << *sog_kn << " kn";
  return static_cast<uint32_t>(std::min(1022L, std::lround(*sog_kn * 10.0)));
}

uint32_t Cog(const std::optional<double>& cog_deg) {
  if (!cog_deg) return 3600;
  LOOKOUT_CHECK(std::isfinite(*cog_deg) && *cog_deg >= 0.0 && *cog_deg <= 360.0)
      << "AIS COG " << *cog_deg;
  return static_cast<uint32_t>(std::lround(*cog_deg * 10.0) % 3600);
}

uint32_t Heading(const std::optional<double>& heading_deg) {
  if (!heading_deg) return 511;
  LOOKOUT_CHECK(std::isfinite(*heading_deg) && *heading_deg >= 0.0 && *heading_deg <= 360.0)
      << "AIS heading " << *heading_deg;
  return static_cast<uint32_t>(std::lround(*heading_deg) % 360);
}

uint32_t UtcSecond(const std::optional<int>& second) {
  if (!second) return 60;
  LOOKOUT_CHECK(*second >= 0 && *second <= 59) << "AIS time stamp " << *second;
  return static_cast<uint32_t>(*second);
}

// ROT_AIS = 4.733 sqrt(ROT deg/min), signed, at most 126 (720 deg/min); the raw indicator when
// no rate is given (-128 not available, +-127 turning faster than 5 deg per 30 s).
int32_t RotIndicator(const AisPositionReport& p) {
  if (!p.rot_deg_per_min) {
    LOOKOUT_CHECK(p.rot_indicator >= -128 && p.rot_indicator <= 127)
        << "AIS rate of turn indicator " << p.rot_indicator;
    return p.rot_indicator;
  }
  LOOKOUT_CHECK(std::isfinite(*p.rot_deg_per_min)) << "AIS rate of turn " << *p.rot_deg_per_min;
  const double root = 4.733 * std::sqrt(std::abs(*p.rot_deg_per_min));
  const int32_t magnitude = static_cast<int32_t>(std::min(126L, std::lround(root)));
  return *p.rot_deg_per_min < 0.0 ? -magnitude : magnitude;
}

void Dimensions(const std::optional<AisDimensions>& d, BitWriter* w) {
  const AisDimensions dims = d.value_or(AisDimensions{});
  w->Unsigned(static_cast<uint32_t>(std::clamp(dims.to_bow_m, 0, 511)), 9);
  w->Unsigned(static_cast<uint32_t>(std::clamp(dims.to_stern_m, 0, 511)), 9);
  w->Unsigned(static_cast<uint32_t>(std::clamp(dims.to_port_m, 0, 63)), 6);
  w->Unsigned(static_cast<uint32_t>(std::clamp(dims.to_starboard_m, 0, 63)), 6);
}

uint32_t ShipType(const std::optional<int>& type) {
  if (!type) return 0;
  LOOKOUT_CHECK(*type >= 1 && *type <= 255) << "AIS ship type " << *type;
  return static_cast<uint32_t>(*type);
}

// Messages 1, 2, 3 (Annex 8 Table 45), 168 bits.
void ClassAPosition(const AisPositionReport& p, BitWriter* w) {
  const int status = p.nav_status.value_or(15);
  LOOKOUT_CHECK(status >= 0 && status <= 15) << "AIS navigational status " << status;
  w->Unsigned(static_cast<uint32_t>(status), 4);
  w->Signed(RotIndicator(p), 8);
  w->Unsigned(Sog(p.sog_kn), 10);
  w->Flag(p.position_accurate);
  Position(p.position, w);
  w->Unsigned(Cog(p.cog_deg), 12);
  w->Unsigned(Heading(p.heading_deg), 9);
  w->Unsigned(UtcSecond(p.utc_second), 6);
  w->Unsigned(0, 2);  // manoeuvre indicator: not available
  w->Unsigned(0, 3);  // spare
  w->Flag(p.raim);
  w->Unsigned(0, 19);  // radio status
}

// Message 18 (Annex 8 Table 49), 168 bits.
void ClassBPosition(const AisPositionReport& p, BitWriter* w) {
  w->Unsigned(0, 8);  // regional reserved
  w->Unsigned(Sog(p.sog_kn), 10);
  w->Flag(p.position_accurate);
  Position(p.position, w);
  w->Unsigned(Cog(p.cog_deg), 12);
  w->Unsigned(Heading(p.heading_deg), 9);
  w->Unsigned(UtcSecond(p.utc_second), 6);
  w->Unsigned(0, 2);  // regional reserved
  w->Flag(true);      // class B unit: CS (carrier sense)
  w->Flag(false);     // no display
  w->Flag(false);     // no DSC
  w->Flag(true);      // whole marine band
  w->Flag(false);     // message 22 not accepted
  w->Flag(false);     // autonomous mode
  w->Flag(p.raim);
  w->Unsigned(0, 20);  // radio status
}

// Message 5 (Annex 8 Table 48), 424 bits.
void StaticVoyage(const AisStaticData& s, BitWriter* w) {
  w->Unsigned(0, 2);  // AIS version: ITU-R M.1371-1
  const int imo = s.imo_number.value_or(0);
  LOOKOUT_CHECK(imo >= 0 && imo < (1 << 30)) << "AIS IMO number " << imo;
  w->Unsigned(static_cast<uint32_t>(imo), 30);
  w->Text(s.callsign, 7);
  w->Text(s.name, 20);
  w->Unsigned(ShipType(s.ship_type), 8);
  Dimensions(s.dimensions, w);
  w->Unsigned(1, 4);   // EPFD: GPS
  w->Unsigned(0, 4);   // ETA month: not available
  w->Unsigned(0, 5);   // day
  w->Unsigned(24, 5);  // hour
  w->Unsigned(60, 6);  // minute
  const double draught_m = s.draught_m.value_or(0.0);
  LOOKOUT_CHECK(std::isfinite(draught_m) && draught_m >= 0.0) << "AIS draught " << draught_m;
  w->Unsigned(static_cast<uint32_t>(std::min(255L, std::lround(draught_m * 10.0))), 8);
  w->Text(s.destination, 20);
  w->Flag(false);     // DTE available
  w->Unsigned(0, 1);  // spare
}

// Message 24 part A (160 bits) or part B (168 bits).
void ClassBStatic(const AisMessage& m, const AisStaticData& s, BitWriter* w) {
  const int part = s.part.value_or(-1);
  LOOKOUT_CHECK(part == 0 || part == 1) << "AIS message 24 needs part 0 (A) or 1 (B), got " << part;
  w->Unsigned(static_cast<uint32_t>(part), 2);
  if (part == 0) {
    w->Text(s.name, 20);
    return;
  }
  w->Unsigned(ShipType(s.ship_type), 8);
  w->Text(std::string("LKO"), 3);  // vendor id
  w->Unsigned(0, 4);               // unit model code
  w->Unsigned(0, 20);              // serial number
  w->Text(s.callsign, 7);
  if (m.mmsi / 10000000 == 98) {
    w->Unsigned(s.mothership_mmsi.value_or(0), 30);
  } else {
    Dimensions(s.dimensions, w);
  }
  w->Unsigned(0, 6);  // spare
}

}  // namespace

AisPayload EncodeAisMessage(const AisMessage& m) {
  BitWriter w;
  Header(m, &w);
  switch (m.type) {
    case 1:
    case 2:
    case 3:
      LOOKOUT_CHECK(m.position) << "AIS message " << m.type << " needs a position report";
      ClassAPosition(*m.position, &w);
      break;
    case 18:
      LOOKOUT_CHECK(m.position) << "AIS message 18 needs a position report";
      ClassBPosition(*m.position, &w);
      break;
    case 5:
      LOOKOUT_CHECK(m.static_data) << "AIS message 5 needs static data";
      StaticVoyage(*m.static_data, &w);
      break;
    case 24:
      LOOKOUT_CHECK(m.static_data) << "AIS message 24 needs static data";
      ClassBStatic(m, *m.static_data, &w);
      break;
    default:
      LOOKOUT_CHECK(false) << "AIS message type " << m.type
                           << " is not encoded (1, 2, 3, 5, 18 and 24 are)";
  }
  return w.Armour();
}

std::vector<std::string> AisSentences(const AisPayload& payload, char channel, int sequence_id,
                                      bool own_ship, int max_payload_chars) {
  LOOKOUT_CHECK(max_payload_chars >= 1 && max_payload_chars <= 62)
      << "AIS payload characters per sentence " << max_payload_chars;
  LOOKOUT_CHECK(sequence_id >= 0 && sequence_id <= 9)
      << "AIS sequential message id " << sequence_id;
  LOOKOUT_CHECK(payload.fill_bits >= 0 && payload.fill_bits <= 5)
      << "AIS fill bits " << payload.fill_bits;
  const size_t size = payload.payload.size();
  const size_t per = static_cast<size_t>(max_payload_chars);
  const int count = std::max<int>(1, static_cast<int>((size + per - 1) / per));
  LOOKOUT_CHECK(count <= 9) << "AIS payload of " << size << " characters needs " << count
                            << " sentences, more than 9";
  const std::string address = own_ship ? "AIVDO" : "AIVDM";
  const std::string channel_text = channel ? std::string(1, channel) : std::string();
  std::vector<std::string> sentences;
  for (int i = 0; i < count; ++i) {
    const bool last = i == count - 1;
    const std::string body = address + "," + std::to_string(count) + "," + std::to_string(i + 1) +
                             "," + (count > 1 ? std::to_string(sequence_id) : std::string()) + "," +
                             channel_text + "," +
                             payload.payload.substr(static_cast<size_t>(i) * per, per) + "," +
                             std::to_string(last ? payload.fill_bits : 0);
    sentences.push_back(FrameNmeaSentence('!', body));
  }
  return sentences;
}

}  // namespace lookout
