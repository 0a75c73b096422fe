#include "core/nav/ais.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace lookout {
namespace {

// Sentences from real stations with published decodes: the first from the gpsd "AIVDM/AIVDO
// protocol decoding" document, the others from gpsd's test/sample.aivdm (Kurt Schwehr, Mike
// Greene, Nirgal; checked there with the noaadata tools and the Maritec decoder).
const std::vector<std::string> kPublished = {
    "!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C",
    "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A",
    "!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42",
    "!AIVDM,1,1,,B,25Cjtd0Oj;Jp7ilG7=UkKBoB0<06,0*60",
    "!AIVDM,1,1,,A,38Id705000rRVJhE7cl9n;160000,0*40",
    "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
    "!AIVDM,2,2,1,A,88888888880,2*25",
    "!AIVDM,1,1,,A,B52K>;h00Fc>jpUlNV@ikwpUoP06,0*4C",
    "!AIVDM,1,1,,B,B5O6hr00<veEKmUaMFdEow`UWP06,0*4F",
    "!AIVDM,1,1,,B,C5N3SRgPEnJGEBT>NhWAwwo862PaLELTBJ:V00000000S0D:R220,0*0B",
    "!AIVDM,1,1,,A,H42O55i18tMET00000000000000,2*6D",
    "!AIVDM,1,1,,A,H42O55lti4hhhilD3nink000?050,0*40",
};

NmeaSentence Framed(const std::string& line) {
  const NmeaParseResult r = ParseNmeaSentence(line);
  EXPECT_TRUE(r.ok()) << r.message;
  return r.sentence;
}

AisMessage DecodeOne(const std::string& line) {
  AisDecoder decoder;
  const AisDecoded d = decoder.Add(Framed(line), 0.0);
  EXPECT_TRUE(d.ok()) << d.message;
  EXPECT_TRUE(d.ais) << line;
  return d.ais.value_or(AisMessage{});
}

// Builds payloads bit by bit, for values the published sentences do not show.
class BitWriter {
 public:
  void Put(int64_t value, int bits) {
    // Wider than 64 bits (runs of zeros): the sign fills the high bits.
    for (int i = bits - 1; i >= 0; --i) {
      bits_.push_back(i >= 63 ? (value < 0 ? 1 : 0) : static_cast<int>((value >> i) & 1));
    }
  }
  std::string Sentence() const {
    std::vector<int> bits = bits_;
    const int fill = static_cast<int>((6 - bits.size() % 6) % 6);
    bits.resize(bits.size() + static_cast<size_t>(fill), 0);
    std::string payload;
    for (size_t i = 0; i < bits.size(); i += 6) {
      int v = 0;
      for (size_t j = 0; j < 6; ++j) v = v * 2 + bits[i + j];
      payload += static_cast<char>(v < 40 ? v + 48 : v + 56);
    }
    return FrameNmeaSentence('!', "AIVDM,1,1,,A," + payload + "," + std::to_string(fill));
  }

 private:
  std::vector<int> bits_;
};

// A class A report with every field at its "not available" value (ITU-R M.1371 Table 45).
std::string UnavailableClassA() {
  BitWriter w;
  w.Put(1, 6);
  w.Put(0, 2);
  w.Put(211000001, 30);
  w.Put(15, 4);     // navigational status not defined
  w.Put(-128, 8);   // rate of turn not available
  w.Put(1023, 10);  // SOG not available
  w.Put(0, 1);
  w.Put(181 * 600000, 28);  // longitude not available
  w.Put(91 * 600000, 27);   // latitude not available
  w.Put(3600, 12);          // COG not available
  w.Put(511, 9);            // heading not available
  w.Put(60, 6);             // time stamp not available
  w.Put(0, 2 + 3 + 1 + 19);
  return w.Sentence();
}

TEST(DecodeAis, ClassAPositionFromGpsdDocument) {
  const AisMessage m = DecodeOne(kPublished[0]);
  EXPECT_EQ(m.type, 1);
  EXPECT_EQ(m.mmsi, 366053209u);
  EXPECT_EQ(m.channel, 'B');
  ASSERT_TRUE(m.position);
  const AisPositionReport& p = *m.position;
  EXPECT_FALSE(p.class_b);
  EXPECT_EQ(p.nav_status.value(), 3);  // restricted manoeuvrability
  EXPECT_EQ(p.rot_indicator, 0);
  EXPECT_DOUBLE_EQ(p.rot_deg_per_min.value(), 0.0);
  EXPECT_DOUBLE_EQ(p.sog_kn.value(), 0.0);
  EXPECT_NEAR(p.position->lon_deg, -122.341618, 1e-6);
  EXPECT_NEAR(p.position->lat_deg, 37.802118, 1e-6);
  EXPECT_NEAR(p.cog_deg.value(), 219.3, 1e-9);
  EXPECT_DOUBLE_EQ(p.heading_deg.value(), 1.0);
  EXPECT_EQ(p.utc_second.value(), 59);
}

TEST(DecodeAis, ClassAPositionsFromGpsdSamples) {
  const AisPositionReport a = DecodeOne(kPublished[1]).position.value();
  EXPECT_EQ(a.nav_status.value(), 0);
  EXPECT_EQ(a.rot_indicator, -127);  // turning left faster than 5 deg per 30 s: no value
  EXPECT_FALSE(a.rot_deg_per_min);
  EXPECT_DOUBLE_EQ(a.sog_kn.value(), 12.3);
  EXPECT_TRUE(a.position_accurate);
  EXPECT_NEAR(a.position->lon_deg, -123.395383333, 1e-8);
  EXPECT_NEAR(a.position->lat_deg, 48.38163333333, 1e-8);
  EXPECT_NEAR(a.cog_deg.value(), 224.0, 1e-9);
  EXPECT_DOUBLE_EQ(a.heading_deg.value(), 215.0);
  EXPECT_EQ(a.utc_second.value(), 33);

  const AisPositionReport b = DecodeOne(kPublished[2]).position.value();
  EXPECT_EQ(b.rot_indicator, -128);
  EXPECT_FALSE(b.rot_deg_per_min);
  EXPECT_FALSE(b.heading_deg);  // 511
  EXPECT_NEAR(b.cog_deg.value(), 93.4, 1e-9);
  EXPECT_NEAR(b.position->lon_deg, -70.7582, 1e-8);

  const AisMessage type2 = DecodeOne(kPublished[3]);
  EXPECT_EQ(type2.type, 2);
  EXPECT_EQ(type2.mmsi, 356302000u);
  EXPECT_EQ(type2.position->rot_indicator, 127);
  EXPECT_DOUBLE_EQ(type2.position->sog_kn.value(), 13.9);
  EXPECT_DOUBLE_EQ(type2.position->heading_deg.value(), 91.0);

  const AisMessage type3 = DecodeOne(kPublished[4]);
  EXPECT_EQ(type3.type, 3);
  EXPECT_EQ(type3.mmsi, 563808000u);
  EXPECT_EQ(type3.position->nav_status.value(), 5);  // moored
  EXPECT_NEAR(type3.position->position->lat_deg, 36.91, 1e-8);
  EXPECT_DOUBLE_EQ(type3.position->heading_deg.value(), 352.0);
}

TEST(DecodeAis, RateOfTurnFromIndicator) {
  BitWriter w;
  w.Put(1, 6);
  w.Put(0, 2);
  w.Put(211000002, 30);
  w.Put(0, 4);
  w.Put(-30, 8);  // ROT_AIS -30: (30 / 4.733)^2 deg/min to port
  w.Put(100, 10);
  w.Put(0, 1 + 28 + 27 + 12 + 9 + 6 + 2 + 3 + 1 + 19);
  const AisPositionReport p = DecodeOne(w.Sentence()).position.value();
  EXPECT_NEAR(p.rot_deg_per_min.value(), -(30 / 4.733) * (30 / 4.733), 1e-9);
}

TEST(DecodeAis, NotAvailableValuesAreEmpty) {
  const AisMessage m = DecodeOne(UnavailableClassA());
  ASSERT_TRUE(m.position);
  const AisPositionReport& p = *m.position;
  EXPECT_FALSE(p.nav_status);
  EXPECT_FALSE(p.rot_deg_per_min);
  EXPECT_FALSE(p.sog_kn);
  EXPECT_FALSE(p.position);
  EXPECT_FALSE(p.cog_deg);
  EXPECT_FALSE(p.heading_deg);
  EXPECT_FALSE(p.utc_second);
}

TEST(DecodeAis, StaticAndVoyageDataInTwoFragments) {
  AisDecoder decoder;
  const AisDecoded first = decoder.Add(Framed(kPublished[5]), 10.0);
  EXPECT_TRUE(first.ok()) << first.message;
  EXPECT_FALSE(first.ais);  // waits for fragment 2
  const AisDecoded second = decoder.Add(Framed(kPublished[6]), 10.01);
  ASSERT_TRUE(second.ok()) << second.message;
  ASSERT_TRUE(second.ais);
  const AisMessage& m = *second.ais;
  EXPECT_EQ(m.type, 5);
  EXPECT_EQ(m.mmsi, 351759000u);
  ASSERT_TRUE(m.static_data);
  const AisStaticData& s = *m.static_data;
  EXPECT_EQ(s.name.value(), "EVER DIADEM");
  EXPECT_EQ(s.callsign.value(), "3FOF8");
  EXPECT_EQ(s.ship_type.value(), 70);
  EXPECT_EQ(s.imo_number.value(), 9134270);
  ASSERT_TRUE(s.dimensions);
  EXPECT_EQ(s.dimensions->to_bow_m, 225);
  EXPECT_EQ(s.dimensions->to_stern_m, 70);
  EXPECT_EQ(s.dimensions->to_port_m, 1);
  EXPECT_EQ(s.dimensions->to_starboard_m, 31);
  EXPECT_EQ(s.dimensions->length_m(), 295);
  EXPECT_DOUBLE_EQ(s.draught_m.value(), 12.2);
  EXPECT_EQ(s.destination.value(), "NEW YORK");
  EXPECT_FALSE(m.position);
}

TEST(DecodeAis, ClassBPosition) {
  const AisMessage m = DecodeOne(kPublished[7]);
  EXPECT_EQ(m.type, 18);
  EXPECT_EQ(m.mmsi, 338087471u);
  const AisPositionReport& p = m.position.value();
  EXPECT_TRUE(p.class_b);
  EXPECT_FALSE(p.nav_status);
  EXPECT_DOUBLE_EQ(p.sog_kn.value(), 0.1);
  EXPECT_NEAR(p.position->lon_deg, -74.07213166666666, 1e-8);
  EXPECT_NEAR(p.position->lat_deg, 40.68454, 1e-8);
  EXPECT_NEAR(p.cog_deg.value(), 79.6, 1e-9);
  EXPECT_FALSE(p.heading_deg);
  EXPECT_EQ(p.utc_second.value(), 49);
  EXPECT_TRUE(p.raim);
}

TEST(DecodeAis, ExtendedClassB) {
  const AisMessage m = DecodeOne(kPublished[9]);
  EXPECT_EQ(m.type, 19);
  EXPECT_EQ(m.mmsi, 367059850u);
  EXPECT_DOUBLE_EQ(m.position->sog_kn.value(), 8.7);
  EXPECT_NEAR(m.position->position->lon_deg, -88.8103916667, 1e-8);
  EXPECT_NEAR(m.position->position->lat_deg, 29.543695, 1e-8);
  EXPECT_NEAR(m.position->cog_deg.value(), 335.9, 1e-9);
  EXPECT_FALSE(m.position->raim);
  const AisStaticData& s = m.static_data.value();
  EXPECT_EQ(s.name.value(), "CAPT.J.RIMES");
  EXPECT_EQ(s.ship_type.value(), 70);
  EXPECT_EQ(s.dimensions->to_bow_m, 5);
  EXPECT_EQ(s.dimensions->to_stern_m, 21);
  EXPECT_EQ(s.dimensions->to_port_m, 4);
  EXPECT_EQ(s.dimensions->to_starboard_m, 4);
}

TEST(DecodeAis, ClassBStaticPartsAAndB) {
  const AisMessage a = DecodeOne(kPublished[10]);
  EXPECT_EQ(a.type, 24);
  EXPECT_EQ(a.mmsi, 271041815u);
  EXPECT_EQ(a.static_data->part.value(), 0);
  EXPECT_EQ(a.static_data->name.value(), "PROGUY");
  EXPECT_FALSE(a.static_data->callsign);
  const AisMessage b = DecodeOne(kPublished[11]);
  EXPECT_EQ(b.static_data->part.value(), 1);
  EXPECT_FALSE(b.static_data->name);
  EXPECT_EQ(b.static_data->ship_type.value(), 60);
  EXPECT_EQ(b.static_data->callsign.value(), "TC6163");
  EXPECT_EQ(b.static_data->dimensions->to_bow_m, 0);
  EXPECT_EQ(b.static_data->dimensions->to_stern_m, 15);
  EXPECT_EQ(b.static_data->dimensions->to_port_m, 0);
  EXPECT_EQ(b.static_data->dimensions->to_starboard_m, 5);
}

TEST(AisDecoder, InterleavedChannelsReassembleApart) {
  // gpsd's channel multiplexing test: two type 5 messages, fragments interleaved.
  AisDecoder decoder;
  const std::vector<std::string> lines = {
      "!AIVDM,2,1,6,B,542M92h00001@<7;?G0PD4i@R0<tqA8tj37>220o0h:2240Ht50000000000,0*3B",
      "!AIVDM,2,1,2,A,542M92h00001@<7;?G0PD4i@R0<tqA8tj37>220o0h:2240Ht500000000000000,0*3C",
      "!AIVDM,2,2,2,A,0000002,2*24",
      "!AIVDM,2,2,6,B,00000000000,2*21",
  };
  int complete = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const AisDecoded d = decoder.Add(Framed(lines[i]), static_cast<double>(i));
    EXPECT_TRUE(d.ok()) << d.message;
    EXPECT_EQ(d.fragments_lost, 0);
    if (d.ais) {
      ++complete;
      EXPECT_EQ(d.ais->type, 5);
    }
  }
  EXPECT_EQ(complete, 2);
}

TEST(AisDecoder, FragmentWithoutItsFirstIsLost) {
  AisDecoder decoder;
  const AisDecoded d = decoder.Add(Framed(kPublished[6]), 0.0);
  EXPECT_EQ(d.error, NmeaError::kAisFragmentLost);
  EXPECT_EQ(d.fragments_lost, 1);
  EXPECT_NE(d.message.find("fragment 2 of 2 came without fragment 1"), std::string::npos)
      << d.message;
  EXPECT_FALSE(d.ais);
}

TEST(AisDecoder, RestartedMessageDiscardsTheIncompleteOne) {
  AisDecoder decoder;
  EXPECT_TRUE(decoder.Add(Framed(kPublished[5]), 0.0).ok());
  const AisDecoded again = decoder.Add(Framed(kPublished[5]), 0.1);  // fragment 2 never came
  EXPECT_TRUE(again.ok());
  EXPECT_EQ(again.fragments_lost, 1);
  EXPECT_NE(again.lost_message.find("fragment 2 of 2 missing"), std::string::npos)
      << again.lost_message;
  const AisDecoded done = decoder.Add(Framed(kPublished[6]), 0.2);
  EXPECT_TRUE(done.ais);  // the restarted message completes
}

TEST(AisDecoder, MiddleFragmentMissing) {
  AisDecoder decoder;
  auto fragment = [](int number) {
    return FrameNmeaSentence('!', "AIVDM,3," + std::to_string(number) + ",4,A,55?MbV02;H,0");
  };
  EXPECT_TRUE(decoder.Add(Framed(fragment(1)), 0.0).ok());
  const AisDecoded d = decoder.Add(Framed(fragment(3)), 0.01);
  EXPECT_EQ(d.error, NmeaError::kAisFragmentLost);
  EXPECT_EQ(d.fragments_lost, 2);  // fragment 1 kept, and this one
}

TEST(AisDecoder, IncompleteMessageTimesOut) {
  AisDecoder decoder;
  EXPECT_TRUE(decoder.Add(Framed(kPublished[5]), 0.0).ok());
  const AisDecoded later = decoder.Add(Framed(kPublished[0]), AisDecoder::kFragmentTimeoutS + 1.0);
  EXPECT_TRUE(later.ais);  // the new single-sentence message is fine
  EXPECT_EQ(later.fragments_lost, 1);
  EXPECT_NE(later.lost_message.find("never came"), std::string::npos) << later.lost_message;
}

TEST(AisDecoder, UnknownTypeIsCountedNotAnError) {
  // Type 4, base station report (gpsd sample): complete, but not decoded here.
  AisDecoder decoder;
  const AisDecoded d = decoder.Add(Framed("!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D"), 0.0);
  EXPECT_TRUE(d.ok()) << d.message;
  EXPECT_TRUE(d.unknown_type);
  ASSERT_TRUE(d.ais);
  EXPECT_EQ(d.ais->type, 4);
  EXPECT_EQ(d.ais->mmsi, 3669702u);
  EXPECT_FALSE(d.ais->decoded());
}

TEST(AisDecoder, OwnShipFromVdo) {
  AisDecoder decoder;
  const std::string vdo = FrameNmeaSentence('!', "AIVDO,1,1,,,15M67FC000G?ufbE`FepT@3n00Sa,0");
  const AisDecoded d = decoder.Add(Framed(vdo), 0.0);
  ASSERT_TRUE(d.ais) << d.message;
  EXPECT_TRUE(d.ais->own_ship);
  EXPECT_EQ(d.ais->channel, 0);
}

TEST(AisDecoder, BadPayloadsNamed) {
  AisDecoder decoder;
  const AisDecoded bad_char = decoder.Add(
      Framed(FrameNmeaSentence('!', "AIVDM,1,1,,B,15M67FC000G?ufbExFepT@3n00Sa,0")), 0.0);
  EXPECT_EQ(bad_char.error, NmeaError::kBadAisPayload);
  EXPECT_NE(bad_char.message.find("'x' at 17"), std::string::npos) << bad_char.message;
  const AisDecoded short_report =
      decoder.Add(Framed(FrameNmeaSentence('!', "AIVDM,1,1,,B,15M67FC000G?ufbE,0")), 0.0);
  EXPECT_EQ(short_report.error, NmeaError::kBadAisPayload);
  EXPECT_NE(short_report.message.find("fewer than its 149"), std::string::npos)
      << short_report.message;
  const AisDecoded fill =
      decoder.Add(Framed(FrameNmeaSentence('!', "AIVDM,1,1,,B,15M67FC000G?ufbE,6")), 0.0);
  EXPECT_EQ(fill.error, NmeaError::kBadField);
  const AisDecoded fields = decoder.Add(Framed(FrameNmeaSentence('!', "AIVDM,1,1,,B,15M6")), 0.0);
  EXPECT_EQ(fields.error, NmeaError::kWrongFieldCount);
  const AisDecoded number =
      decoder.Add(Framed(FrameNmeaSentence('!', "AIVDM,2,3,1,B,15M6,0")), 0.0);
  EXPECT_EQ(number.error, NmeaError::kBadField);
  // Found by fuzzing (tests/fuzz/findings/nmea): message ids and MMSIs no station sends were
  // good messages of an unknown type.
  for (const char* payload : {"05M67FC000G?ufbE`FepT@3n00Sa", "w5M67FC000G?ufbE`FepT@3n00Sa"}) {
    const AisDecoded id = decoder.Add(
        Framed(FrameNmeaSentence('!', std::string("AIVDM,1,1,,B,") + payload + ",0")), 0.0);
    EXPECT_EQ(id.error, NmeaError::kBadAisPayload) << payload;
    EXPECT_NE(id.message.find("is not an AIS message"), std::string::npos) << id.message;
  }
  const AisDecoded mmsi =
      decoder.Add(Framed(FrameNmeaSentence('!', "AIVDM,1,1,,B,1?wwwwh,0")), 0.0);
  EXPECT_EQ(mmsi.error, NmeaError::kBadAisPayload);
  EXPECT_NE(mmsi.message.find("MMSI 1073741823 has more than 9 digits"), std::string::npos)
      << mmsi.message;
}

// gpsd's decoder (Debian gpsd-clients) reads the same sentences independently of ours: every
// field both decode must agree, "not available" included.
TEST(DecodeAis, AgreesWithGpsdecode) {
  if (std::system("command -v gpsdecode > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gpsdecode (Debian package gpsd-clients) is not installed";
  }
  std::vector<std::string> lines = kPublished;
  lines.push_back(UnavailableClassA());
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path input = dir / ("lookout_ais_" + std::to_string(::getpid()) + ".nmea");
  {
    std::ofstream out(input);
    for (const std::string& line : lines) out << line << "\r\n";
  }
  const std::string command = "gpsdecode -j < '" + input.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) text.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << command;
  std::filesystem::remove(input);

  std::map<std::pair<int, uint32_t>, nlohmann::json> gpsd;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    const std::string line = text.substr(begin, end - begin);
    begin = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    gpsd[{j.at("type").get<int>(), j.at("mmsi").get<uint32_t>()}] = j;
  }

  AisDecoder decoder;
  int compared = 0;
  for (const std::string& line : lines) {
    const AisDecoded d = decoder.Add(Framed(line), 0.0);
    ASSERT_TRUE(d.ok()) << d.message;
    if (!d.ais) continue;
    const AisMessage& m = *d.ais;
    SCOPED_TRACE(line);
    const auto it = gpsd.find({m.type, m.mmsi});
    ASSERT_NE(it, gpsd.end()) << "gpsdecode gave nothing for type " << m.type << " MMSI " << m.mmsi;
    const nlohmann::json& j = it->second;
    if (m.position) {
      const AisPositionReport& p = *m.position;
      EXPECT_NEAR(p.position ? p.position->lat_deg : 91.0, j.at("lat").get<double>(), 1e-6);
      EXPECT_NEAR(p.position ? p.position->lon_deg : 181.0, j.at("lon").get<double>(), 1e-6);
      if (p.sog_kn) {
        EXPECT_NEAR(*p.sog_kn, j.at("speed").get<double>(), 1e-9);
      } else {
        EXPECT_EQ(j.at("speed"), "nan");  // gpsd's word for SOG 102.3
      }
      EXPECT_NEAR(p.cog_deg.value_or(360.0), j.at("course").get<double>(), 1e-9);
      EXPECT_EQ(p.heading_deg.value_or(511.0), j.at("heading").get<double>());
      EXPECT_EQ(p.utc_second.value_or(60), j.at("second").get<int>());
      if (!p.class_b) {
        EXPECT_EQ(p.nav_status.value_or(15), j.at("status").get<int>());
      }
      EXPECT_EQ(p.raim, j.at("raim").get<bool>());
    }
    if (m.static_data) {
      const AisStaticData& s = *m.static_data;
      if (s.name) {
        EXPECT_EQ(*s.name, j.at("shipname").get<std::string>());
      }
      if (s.callsign) {
        EXPECT_EQ(*s.callsign, j.at("callsign").get<std::string>());
      }
      if (s.ship_type) {
        EXPECT_EQ(*s.ship_type, j.at("shiptype").get<int>());
      }
      if (s.dimensions) {
        EXPECT_EQ(s.dimensions->to_bow_m, j.at("to_bow").get<int>());
        EXPECT_EQ(s.dimensions->to_stern_m, j.at("to_stern").get<int>());
        EXPECT_EQ(s.dimensions->to_port_m, j.at("to_port").get<int>());
        EXPECT_EQ(s.dimensions->to_starboard_m, j.at("to_starboard").get<int>());
      }
      if (s.imo_number) {
        EXPECT_EQ(*s.imo_number, j.at("imo").get<int>());
      }
      if (s.destination) {
        EXPECT_EQ(*s.destination, j.at("destination").get<std::string>());
      }
      if (s.draught_m) {
        EXPECT_NEAR(*s.draught_m, j.at("draught").get<double>(), 1e-9);
      }
    }
    ++compared;
  }
  EXPECT_EQ(compared, 12);  // 11 published messages (type 5 in two sentences) and ours
}

}  // namespace
}  // namespace lookout
