#pragma once

#include "core/nav/nmea_data.h"
#include "core/nav/nmea_sentence.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace lookout {

// AIS messages from !AIVDM (other ships) and !AIVDO (own ship) sentences: field meanings and
// bit layouts of ITU-R M.1371-5 Annex 8, as documented for gpsd in "AIVDM/AIVDO protocol
// decoding". A value a station reports as "not available" is an empty optional.

// Messages 1, 2, 3 (class A position report), 18 (class B) and 19 (extended class B).
struct AisPositionReport {
  bool class_b = false;
  // Class A navigational status: 0 under way using engine, 1 at anchor, 2 not under command,
  // 3 restricted manoeuvrability, 5 moored, 7 fishing, 8 sailing, 14 AIS-SART; 15 not defined.
  std::optional<int> nav_status;
  std::optional<LatLon> position;     // lon 181 / lat 91: not available
  std::optional<double> sog_kn;       // 102.3: not available; 102.2 means 102.2 or more
  std::optional<double> cog_deg;      // 360: not available
  std::optional<double> heading_deg;  // 511: not available
  // Class A rate of turn, ROT_AIS = 4.733 sqrt(deg/min), negative to port. Empty when not
  // available (-128) or when only the direction is known (+-127: more than 5 deg per 30 s).
  std::optional<double> rot_deg_per_min;
  int rot_indicator = -128;        // the raw ROT_AIS field, -128..127
  bool position_accurate = false;  // better than 10 m (DGNSS)
  std::optional<int> utc_second;   // of the report's UTC minute; 60-63: not available
  bool raim = false;
};

// Dimensions from the position reference point (ITU-R M.1371 Fig. 42): A to the bow, B to the
// stern, C to port, D to starboard.
struct AisDimensions {
  int to_bow_m = 0;
  int to_stern_m = 0;
  int to_port_m = 0;
  int to_starboard_m = 0;
  int length_m() const { return to_bow_m + to_stern_m; }
  int beam_m() const { return to_port_m + to_starboard_m; }
};

// Messages 5 (class A static and voyage data), 19 (its static part) and 24 (class B static
// data, part A: the name; part B: type, call sign and dimensions). Each field is set only when
// the message carries it and the station filled it in.
struct AisStaticData {
  std::optional<int> part;  // message 24: 0 for part A, 1 for part B
  std::optional<std::string> name;
  std::optional<std::string> callsign;
  std::optional<int> ship_type;  // 1..255; 0 (not available) is empty. 30 fishing, 36 sailing...
  std::optional<AisDimensions> dimensions;  // all four 0: not available
  std::optional<int> imo_number;            // message 5
  std::optional<std::string> destination;   // message 5
  std::optional<double> draught_m;          // message 5
  std::optional<uint32_t> mothership_mmsi;  // 24 part B of an auxiliary craft (MMSI 98xxxxxxx)
};

// One complete AIS message.
struct AisMessage {
  int type = 0;  // ITU-R M.1371 message id, 1..27
  int repeat = 0;
  uint32_t mmsi = 0;
  bool own_ship = false;  // from !AIVDO
  char channel = 0;       // 'A' or 'B' (some receivers send '1' or '2'); 0 when not given
  std::optional<AisPositionReport> position;
  std::optional<AisStaticData> static_data;
  bool decoded() const { return position || static_data; }
};

// What one VDM/VDO sentence gave.
struct AisDecoded {
  NmeaError error = NmeaError::kNone;
  std::string message;            // what was wrong with this sentence
  std::optional<AisMessage> ais;  // set when the sentence completed a message
  bool unknown_type = false;      // complete, but a type not decoded here (not an error)
  int fragments_lost = 0;         // fragments discarded because their message was incomplete
  std::string lost_message;       // which message, and why
  bool ok() const { return error == NmeaError::kNone; }
};

// Decodes a complete message from its 6-bit armoured payload (ITU-R M.1371 Annex 8, §3.3.7)
// and its fill bits (0..5, the unused bits at the end of the last sextet).
AisDecoded DecodeAisPayload(std::string_view payload, int fill_bits);

// Reassembles multi-sentence messages and decodes them. Fragments of a message are told apart
// by sentence (VDM/VDO), channel and sequential message id (IEC 61162-1 VDM fields 3-4), so
// messages on both channels may interleave. A fragment out of turn, a message restarted before
// its last fragment or one not completed within kFragmentTimeoutS discards the fragments kept.
class AisDecoder {
 public:
  // Fragments of one message follow each other within milliseconds; this is generous.
  static constexpr double kFragmentTimeoutS = 5.0;

  // A framed !AIVDM or !AIVDO sentence and its receive time (steady seconds).
  AisDecoded Add(const NmeaSentence& sentence, double receive_time_s);
  void Reset() { pending_.clear(); }

 private:
  struct Pending {
    int count = 0;
    int received = 0;
    std::string payload;
    double time_s = 0.0;
  };
  int ExpireBefore(double time_s, std::string* lost_message);

  std::map<std::string, Pending> pending_;
};

}  // namespace lookout
