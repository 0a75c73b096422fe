#include "core/nav/nav_decoder.h"

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";
constexpr const char* kAis = "!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C";

long Total(const NavInputStatus& s) {
  return s.sentences_ok + s.bad_checksum + s.too_long + s.malformed + s.unknown;
}

// Issue 18's "Bad input" list, each named in last_error and counted; the input goes on.
struct BadInput {
  const char* what;
  std::string line;
  long NavInputStatus::*counter;
  const char* named;  // in last_error
};

TEST(NavDecoder, EveryBadInputNamedAndCounted) {
  const std::string rmc = kRmc;
  const std::vector<BadInput> inputs = {
      {"bad checksum", rmc.substr(0, rmc.size() - 1) + "B", &NavInputStatus::bad_checksum,
       "bad checksum: GPRMC: checksum *6B"},
      {"truncated", rmc.substr(0, 40), &NavInputStatus::malformed, "truncated"},
      {"binary garbage", std::string("\x8f\x00\x13$\xff", 5), &NavInputStatus::malformed,
       "not printable: byte 0x8F at column 1"},
      {"10 kB line", "$GPRMC," + std::string(10240, '7') + "*00", &NavInputStatus::too_long,
       "too long: line of 10252 characters"},
      {"wrong field count", "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394*11",
       &NavInputStatus::malformed, "GPRMC has 9 fields, expected 11 to 13"},
      {"latitude 95", "$GPRMC,123519,A,9500.000,N,01131.000,E,022.4,084.4,230394,003.1,W*66",
       &NavInputStatus::malformed, "out of range: GPRMC field 3 (latitude)"},
      {"NaN", "$HEHDT,NaN,T*60", &NavInputStatus::malformed,
       "not a number: HEHDT field 1 (heading)"},
      {"missing AIS fragment", "!AIVDM,2,2,1,A,88888888880,2*25",
       &NavInputStatus::ais_fragments_lost, "AIS fragment lost: AIS message VDM 1 on channel A"},
  };
  NavDecoder decoder;
  double t = 0.0;
  for (const BadInput& input : inputs) {
    SCOPED_TRACE(input.what);
    const NavInputStatus before = decoder.status();
    NavLine out;
    EXPECT_NO_THROW(out = decoder.Decode(input.line, t));
    EXPECT_FALSE(out.sentence.ok());
    EXPECT_FALSE(out.ais);
    EXPECT_TRUE(std::holds_alternative<std::monostate>(out.sentence.data));
    EXPECT_EQ(decoder.status().*input.counter, before.*input.counter + 1);
    EXPECT_NE(decoder.status().last_error.find(input.named), std::string::npos)
        << decoder.status().last_error;
    EXPECT_DOUBLE_EQ(decoder.status().last_error_time_s, t);
    // The rest goes on: the next good sentence decodes.
    const NavLine good = decoder.Decode(kRmc, t + 0.5);
    EXPECT_TRUE(good.sentence.ok()) << good.sentence.message;
    EXPECT_TRUE(std::holds_alternative<RmcData>(good.sentence.data));
    t += 1.0;
  }
  const NavInputStatus& s = decoder.status();
  EXPECT_EQ(s.bad_checksum, 1);
  EXPECT_EQ(s.too_long, 1);
  EXPECT_EQ(s.malformed, 5);
  // The orphan fragment framed fine: it is among the good sentences, its message lost.
  EXPECT_EQ(s.sentences_ok, static_cast<long>(inputs.size()) + 1);
  EXPECT_EQ(s.ais_fragments_lost, 1);
  EXPECT_EQ(Total(s), 2 * static_cast<long>(inputs.size()));
}

TEST(NavDecoder, UnknownAisTypeCountedNotAnError) {
  NavDecoder decoder;
  const NavLine out = decoder.Decode("!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D", 0.0);
  EXPECT_TRUE(out.sentence.ok()) << out.sentence.message;
  ASSERT_TRUE(out.ais);
  EXPECT_EQ(out.ais->type, 4);
  EXPECT_EQ(decoder.status().ais_unknown_types, 1);
  EXPECT_EQ(decoder.status().ais_messages, 0);
  EXPECT_EQ(decoder.status().sentences_ok, 1);
  EXPECT_TRUE(decoder.status().last_error.empty());
}

TEST(NavDecoder, UnknownSentencesCountedQuietly) {
  NavDecoder decoder;
  decoder.Decode("$GPGSV,1,1,00*79", 0.0);
  EXPECT_EQ(decoder.status().unknown, 1);
  EXPECT_TRUE(decoder.status().last_error.empty());
}

TEST(NavDecoder, AisAndNmeaSideBySide) {
  NavDecoder decoder;
  const NavLine ais = decoder.Decode(kAis, 0.0);
  ASSERT_TRUE(ais.ais) << ais.sentence.message;
  EXPECT_EQ(ais.ais->mmsi, 366053209u);
  EXPECT_EQ(ais.sentence.source, "AIVDM");
  const NavLine rmc = decoder.Decode(std::string(kRmc) + "\r\n", 0.1);
  EXPECT_TRUE(std::holds_alternative<RmcData>(rmc.sentence.data));
  EXPECT_EQ(decoder.status().ais_messages, 1);
  EXPECT_EQ(decoder.status().sentences_ok, 2);
}

TEST(NavDecoder, FragmentsLostWhenAMessageRestarts) {
  NavDecoder decoder;
  const std::string first =
      "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C";
  decoder.Decode(first, 0.0);
  const NavLine restart = decoder.Decode(first, 0.1);
  EXPECT_TRUE(restart.sentence.ok());
  EXPECT_EQ(decoder.status().ais_fragments_lost, 1);
  EXPECT_NE(decoder.status().last_error.find("fragment 2 of 2 missing"), std::string::npos)
      << decoder.status().last_error;
  const NavLine done = decoder.Decode("!AIVDM,2,2,1,A,88888888880,2*25", 0.2);
  ASSERT_TRUE(done.ais);
  EXPECT_EQ(done.ais->static_data->name.value(), "EVER DIADEM");
}

TEST(NavDecoder, LongSentencesAcceptedAndCounted) {
  NavDecoder decoder;
  std::string body = "GPTXT,01,01,02,";
  body += std::string(100, 'A');
  decoder.Decode(FrameNmeaSentence('$', body), 0.0);
  EXPECT_EQ(decoder.status().long_sentences, 1);
  EXPECT_EQ(decoder.status().unknown, 1);  // TXT is not read
  EXPECT_EQ(decoder.status().sentences_ok, 0);
  decoder.Decode(kRmc, 0.0);
  EXPECT_EQ(decoder.status().long_sentences, 1);
}

TEST(NavDecoder, BlankLinesIgnored) {
  NavDecoder decoder;
  decoder.Decode("", 0.0);
  decoder.Decode("\r\n", 0.0);
  EXPECT_EQ(Total(decoder.status()), 0);
}

// Random bytes, and valid sentences cut and corrupted at random: nothing throws, every line is
// counted once.
TEST(NavDecoder, SurvivesGarbage) {
  std::mt19937 random(18);
  const std::vector<std::string> good = {
      kRmc,
      kAis,
      "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47",
      "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
      "!AIVDM,2,2,1,A,88888888880,2*25",
      "$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,,123519.00,A*75",
  };
  NavDecoder decoder;
  long lines = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string line;
    if (i % 3 == 0) {
      line.resize(random() % 200);
      for (char& c : line) c = static_cast<char>(random() % 256);
    } else {
      line = good[random() % good.size()];
      line = line.substr(0, random() % (line.size() + 1));
      if (!line.empty() && i % 3 == 1) line[random() % line.size()] = static_cast<char>(random());
      // Re-checksum some so that the corruption reaches the decoders behind the framing.
      if (line.size() > 4 && i % 6 == 2) {
        const size_t star = line.find('*');
        line = FrameNmeaSentence(
            line[0], line.substr(1, star == std::string::npos ? std::string::npos : star - 1));
      }
    }
    bool blank = true;
    for (char c : line) blank = blank && (c == ' ' || c == '\t' || c == '\r' || c == '\n');
    if (!blank) ++lines;
    EXPECT_NO_THROW(decoder.Decode(line, i * 0.01));
  }
  EXPECT_EQ(Total(decoder.status()), lines);
  EXPECT_GT(decoder.status().sentences_ok, 0);
  EXPECT_GT(decoder.status().malformed, 0);
  EXPECT_GT(decoder.status().bad_checksum, 0);
}

}  // namespace
}  // namespace lookout
