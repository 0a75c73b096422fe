#include "core/nav/ais_encode.h"

#include "core/nav/ais.h"
#include "core/util/check.h"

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

AisMessage ClassA() {
  AisMessage m;
  m.type = 1;
  m.mmsi = 235012345;
  AisPositionReport& p = m.position.emplace();
  p.nav_status = 0;
  p.rot_deg_per_min = 18.0;
  p.sog_kn = 14.3;
  p.position_accurate = false;
  p.position = LatLon{54.321234, -10.123456};
  p.cog_deg = 271.4;
  p.heading_deg = 270.0;
  p.utc_second = 37;
  p.raim = true;
  return m;
}

AisMessage ClassB() {
  AisMessage m;
  m.type = 18;
  m.mmsi = 244123456;
  AisPositionReport& p = m.position.emplace();
  p.class_b = true;
  p.sog_kn = 6.1;
  p.position = LatLon{-33.85, 151.2};
  p.cog_deg = 12.3;
  p.utc_second = 5;
  return m;
}

AisMessage StaticVoyage() {
  AisMessage m;
  m.type = 5;
  m.mmsi = 235012345;
  AisStaticData& s = m.static_data.emplace();
  s.name = "PRIDE OF KENT";
  s.callsign = "MQPK9";
  s.ship_type = 60;
  s.imo_number = 9223772;
  s.dimensions = AisDimensions{60, 60, 14, 14};
  s.draught_m = 6.4;
  s.destination = "DOVER";
  return m;
}

AisMessage ClassBStatic(int part) {
  AisMessage m;
  m.type = 24;
  m.mmsi = 244123456;
  AisStaticData& s = m.static_data.emplace();
  s.part = part;
  if (part == 0) {
    s.name = "SEA SPRAY";
  } else {
    s.ship_type = 37;
    s.callsign = "PD1234";
    s.dimensions = AisDimensions{6, 6, 2, 2};
  }
  return m;
}

// Frames, reassembles and decodes the sentences with our decoder.
AisMessage RoundTrip(const AisMessage& m, char channel = 'A', int sequence = 3) {
  AisDecoder decoder;
  std::optional<AisMessage> out;
  const std::vector<std::string> sentences = AisSentences(EncodeAisMessage(m), channel, sequence);
  for (const std::string& s : sentences) {
    EXPECT_LE(s.size() + 2, 82u) << s;
    const NmeaParseResult parsed = ParseNmeaSentence(s);
    EXPECT_TRUE(parsed.ok()) << parsed.message;
    const AisDecoded d = decoder.Add(parsed.sentence, 0.0);
    EXPECT_TRUE(d.ok()) << d.message;
    if (d.ais) out = d.ais;
  }
  EXPECT_TRUE(out) << "no message from " << sentences.size() << " sentences";
  return out.value_or(AisMessage{});
}

TEST(EncodeAis, ClassAPositionRoundTrip) {
  const AisMessage in = ClassA();
  const AisMessage out = RoundTrip(in, 'B');
  EXPECT_EQ(out.type, 1);
  EXPECT_EQ(out.mmsi, in.mmsi);
  EXPECT_EQ(out.channel, 'B');
  const AisPositionReport& p = out.position.value();
  EXPECT_EQ(p.nav_status.value(), 0);
  // ROT_AIS = round(4.733 sqrt(18)) = 20: 17.86 deg/min.
  EXPECT_EQ(p.rot_indicator, 20);
  EXPECT_NEAR(p.rot_deg_per_min.value(), 18.0, 0.5);
  EXPECT_DOUBLE_EQ(p.sog_kn.value(), 14.3);
  EXPECT_NEAR(p.position->lat_deg, 54.321234, 1.0 / 600000.0);
  EXPECT_NEAR(p.position->lon_deg, -10.123456, 1.0 / 600000.0);
  EXPECT_NEAR(p.cog_deg.value(), 271.4, 1e-9);
  EXPECT_DOUBLE_EQ(p.heading_deg.value(), 270.0);
  EXPECT_EQ(p.utc_second.value(), 37);
  EXPECT_TRUE(p.raim);
  EXPECT_FALSE(p.position_accurate);
}

TEST(EncodeAis, NotAvailableValuesRoundTrip) {
  AisMessage m;
  m.type = 3;
  m.mmsi = 1;
  m.position.emplace();  // everything empty: "not available"
  const AisPositionReport p = RoundTrip(m).position.value();
  EXPECT_FALSE(p.nav_status);
  EXPECT_FALSE(p.rot_deg_per_min);
  EXPECT_EQ(p.rot_indicator, -128);
  EXPECT_FALSE(p.sog_kn);
  EXPECT_FALSE(p.position);
  EXPECT_FALSE(p.cog_deg);
  EXPECT_FALSE(p.heading_deg);
  EXPECT_FALSE(p.utc_second);
}

TEST(EncodeAis, ClassBPositionRoundTrip) {
  const AisMessage out = RoundTrip(ClassB());
  EXPECT_EQ(out.type, 18);
  const AisPositionReport& p = out.position.value();
  EXPECT_TRUE(p.class_b);
  EXPECT_DOUBLE_EQ(p.sog_kn.value(), 6.1);
  EXPECT_NEAR(p.position->lat_deg, -33.85, 1e-6);
  EXPECT_NEAR(p.position->lon_deg, 151.2, 1e-6);
  EXPECT_NEAR(p.cog_deg.value(), 12.3, 1e-9);
  EXPECT_FALSE(p.heading_deg);
  EXPECT_EQ(p.utc_second.value(), 5);
}

TEST(EncodeAis, StaticAndVoyageDataInTwoSentences) {
  const AisMessage in = StaticVoyage();
  const std::vector<std::string> sentences = AisSentences(EncodeAisMessage(in), 'A', 7);
  ASSERT_EQ(sentences.size(), 2u);  // 424 bits: 71 characters
  EXPECT_EQ(sentences[0].rfind("!AIVDM,2,1,7,A,", 0), 0u) << sentences[0];
  EXPECT_EQ(sentences[1].rfind("!AIVDM,2,2,7,A,", 0), 0u) << sentences[1];
  const AisStaticData s = RoundTrip(in).static_data.value();
  EXPECT_EQ(s.name.value(), "PRIDE OF KENT");
  EXPECT_EQ(s.callsign.value(), "MQPK9");
  EXPECT_EQ(s.ship_type.value(), 60);
  EXPECT_EQ(s.imo_number.value(), 9223772);
  EXPECT_EQ(s.dimensions->length_m(), 120);
  EXPECT_EQ(s.dimensions->beam_m(), 28);
  EXPECT_DOUBLE_EQ(s.draught_m.value(), 6.4);
  EXPECT_EQ(s.destination.value(), "DOVER");
}

TEST(EncodeAis, ClassBStaticPartsRoundTrip) {
  const AisStaticData a = RoundTrip(ClassBStatic(0)).static_data.value();
  EXPECT_EQ(a.part.value(), 0);
  EXPECT_EQ(a.name.value(), "SEA SPRAY");
  const AisStaticData b = RoundTrip(ClassBStatic(1)).static_data.value();
  EXPECT_EQ(b.part.value(), 1);
  EXPECT_EQ(b.ship_type.value(), 37);
  EXPECT_EQ(b.callsign.value(), "PD1234");
  EXPECT_EQ(b.dimensions->to_bow_m, 6);
  EXPECT_EQ(b.dimensions->to_starboard_m, 2);
}

TEST(EncodeAis, TextIsUpperCasedAndCut) {
  AisMessage m = ClassBStatic(0);
  m.static_data->name = "a very long vessel name indeed";
  EXPECT_EQ(RoundTrip(m).static_data->name.value(), "A VERY LONG VESSEL N");
}

TEST(EncodeAis, OwnShipAsVdo) {
  const std::vector<std::string> s = AisSentences(EncodeAisMessage(ClassA()), 0, 0, true);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].rfind("!AIVDO,1,1,,,", 0), 0u) << s[0];
}

TEST(EncodeAis, BadValuesThrow) {
  AisMessage m = ClassA();
  m.position->position = LatLon{95.0, 0.0};
  EXPECT_THROW(EncodeAisMessage(m), Error);
  m = ClassA();
  m.mmsi = 1u << 30;
  EXPECT_THROW(EncodeAisMessage(m), Error);
  m = ClassA();
  m.type = 4;
  EXPECT_THROW(EncodeAisMessage(m), Error);
  m = StaticVoyage();
  m.type = 24;  // no part
  EXPECT_THROW(EncodeAisMessage(m), Error);
}

// gpsd's decoder (Debian gpsd-clients) reads what we encode, independently of our decoder:
// every field equals what was put in.
TEST(EncodeAis, GpsdecodeReadsWhatWeEncode) {
  if (std::system("command -v gpsdecode > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gpsdecode (Debian package gpsd-clients) is not installed";
  }
  const std::vector<AisMessage> messages = {ClassA(), ClassB(), StaticVoyage(), ClassBStatic(0),
                                            ClassBStatic(1)};
  const std::filesystem::path input =
      std::filesystem::temp_directory_path() /
      ("lookout_ais_encode_" + std::to_string(::getpid()) + ".nmea");
  {
    std::ofstream out(input);
    int sequence = 0;
    for (const AisMessage& m : messages) {
      for (const std::string& s : AisSentences(EncodeAisMessage(m), 'A', sequence++ % 10)) {
        out << s << "\r\n";
      }
    }
  }
  const std::string command = "gpsdecode -j < '" + input.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) text.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << command;
  std::filesystem::remove(input);
  std::vector<nlohmann::json> decoded;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    const std::string line = text.substr(begin, end - begin);
    begin = end == std::string::npos ? text.size() : end + 1;
    if (!line.empty()) decoded.push_back(nlohmann::json::parse(line));
  }
  // gpsd reports parts A and B of a message 24 together, as one record.
  ASSERT_EQ(decoded.size(), messages.size() - 1) << text;

  const nlohmann::json& a = decoded[0];
  EXPECT_EQ(a.at("type"), 1);
  EXPECT_EQ(a.at("mmsi"), 235012345);
  EXPECT_EQ(a.at("status"), 0);
  EXPECT_NEAR(a.at("lat").get<double>(), 54.321234, 1.0 / 600000.0);
  EXPECT_NEAR(a.at("lon").get<double>(), -10.123456, 1.0 / 600000.0);
  EXPECT_NEAR(a.at("speed").get<double>(), 14.3, 1e-9);
  EXPECT_NEAR(a.at("course").get<double>(), 271.4, 1e-9);
  EXPECT_EQ(a.at("heading"), 270);
  EXPECT_EQ(a.at("second"), 37);
  EXPECT_EQ(a.at("raim"), true);
  EXPECT_NEAR(a.at("turn").get<double>(), 18.0, 0.5);  // gpsd's deg/min from ROT_AIS

  const nlohmann::json& b = decoded[1];
  EXPECT_EQ(b.at("type"), 18);
  EXPECT_EQ(b.at("mmsi"), 244123456);
  EXPECT_NEAR(b.at("lat").get<double>(), -33.85, 1e-6);
  EXPECT_NEAR(b.at("lon").get<double>(), 151.2, 1e-6);
  EXPECT_NEAR(b.at("speed").get<double>(), 6.1, 1e-9);
  EXPECT_NEAR(b.at("course").get<double>(), 12.3, 1e-9);
  EXPECT_EQ(b.at("heading"), 511);
  EXPECT_EQ(b.at("second"), 5);

  const nlohmann::json& s = decoded[2];
  EXPECT_EQ(s.at("type"), 5);
  EXPECT_EQ(s.at("shipname"), "PRIDE OF KENT");
  EXPECT_EQ(s.at("callsign"), "MQPK9");
  EXPECT_EQ(s.at("shiptype"), 60);
  EXPECT_EQ(s.at("imo"), 9223772);
  EXPECT_EQ(s.at("to_bow"), 60);
  EXPECT_EQ(s.at("to_stern"), 60);
  EXPECT_EQ(s.at("to_port"), 14);
  EXPECT_EQ(s.at("to_starboard"), 14);
  EXPECT_NEAR(s.at("draught").get<double>(), 6.4, 1e-9);
  EXPECT_EQ(s.at("destination"), "DOVER");

  const nlohmann::json& b24 = decoded[3];
  EXPECT_EQ(b24.at("type"), 24);
  EXPECT_EQ(b24.at("mmsi"), 244123456);
  EXPECT_EQ(b24.at("shipname"), "SEA SPRAY");
  EXPECT_EQ(b24.at("shiptype"), 37);
  EXPECT_EQ(b24.at("callsign"), "PD1234");
  EXPECT_EQ(b24.at("to_bow"), 6);
  EXPECT_EQ(b24.at("to_stern"), 6);
  EXPECT_EQ(b24.at("to_port"), 2);
  EXPECT_EQ(b24.at("to_starboard"), 2);
}

}  // namespace
}  // namespace lookout
