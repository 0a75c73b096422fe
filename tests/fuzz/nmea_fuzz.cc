// The navigation inputs' decoder (core/nav/nav_decoder.h) and the alert commands (ACN) on
// every line of the input: NMEA 0183 and AIS from the ship's network are untrusted.

#include "core/alert/alert_sentences.h"
#include "core/nav/nav_decoder.h"

#include <cmath>

#include "fuzz_harness.h"

namespace {

using lookout::LatLon;

bool InRange(const LatLon& p) {
  return std::abs(p.lat_deg) <= 90.0 && std::abs(p.lon_deg) <= 180.0;
}

template <typename Data>
void CheckPosition(const lookout::NmeaData& data) {
  if (const auto* d = std::get_if<Data>(&data); d && d->position) {
    LOOKOUT_FUZZ_EXPECT(InRange(*d->position));
  }
}

void CheckAis(const lookout::AisMessage& m) {
  LOOKOUT_FUZZ_EXPECT(m.type >= 1 && m.type <= 27);
  LOOKOUT_FUZZ_EXPECT(m.mmsi <= 999999999u);
  if (!m.position) return;
  const lookout::AisPositionReport& p = *m.position;
  if (p.position) LOOKOUT_FUZZ_EXPECT(InRange(*p.position));
  if (p.sog_kn) LOOKOUT_FUZZ_EXPECT(*p.sog_kn >= 0.0 && *p.sog_kn <= 102.2);
  if (p.cog_deg) LOOKOUT_FUZZ_EXPECT(*p.cog_deg >= 0.0 && *p.cog_deg < 360.0);
  if (p.heading_deg) LOOKOUT_FUZZ_EXPECT(*p.heading_deg >= 0.0 && *p.heading_deg < 360.0);
  if (p.rot_deg_per_min) LOOKOUT_FUZZ_EXPECT(std::isfinite(*p.rot_deg_per_min));
}

bool Blank(std::string_view line) {
  return line.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::NavDecoder decoder;
  const lookout::AlertSentenceOptions alert_options;
  long lines = 0;
  double time_s = 0.0;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    time_s += 0.25;  // fragments of one AIS message stay within the decoder's timeout
    if (!Blank(line)) ++lines;
    const lookout::NavLine decoded = decoder.Decode(line, time_s);
    if (decoded.sentence.ok()) {
      CheckPosition<lookout::RmcData>(decoded.sentence.data);
      CheckPosition<lookout::GgaData>(decoded.sentence.data);
      CheckPosition<lookout::GllData>(decoded.sentence.data);
    } else {
      LOOKOUT_FUZZ_EXPECT(!decoded.sentence.message.empty());
    }
    if (decoded.ais) CheckAis(*decoded.ais);
    std::string error;
    if (!lookout::ParseAcn(line, alert_options, &error)) LOOKOUT_FUZZ_EXPECT(!error.empty());
  }
  // Every line that is not blank counts in exactly one class (nav_decoder.h).
  const lookout::NavInputStatus& s = decoder.status();
  LOOKOUT_FUZZ_EXPECT(s.sentences_ok + s.bad_checksum + s.too_long + s.malformed + s.unknown ==
                      lines);
  return 0;
}
