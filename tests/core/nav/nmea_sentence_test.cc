#include "core/nav/nmea_sentence.h"

#include <string>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// The well-known RMC example of the NMEA 0183 references; its checksum is 6A.
constexpr const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";

// A sentence of exactly `chars` characters counted as the standard counts (with <CR><LF>).
std::string SentenceOfLength(size_t chars) {
  std::string body = "GPTXT,01,01,02,";
  const size_t framing = 1 + 3 + 2;  // '$', "*hh", <CR><LF>
  while (body.size() + framing < chars) body += 'A';
  return FrameNmeaSentence('$', body);
}

TEST(NmeaChecksum, GoldenSentences) {
  EXPECT_EQ(NmeaChecksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"),
            0x6Au);
  EXPECT_EQ(FrameNmeaSentence('!', "AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0"),
            "!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C");
}

TEST(ParseNmeaSentence, SplitsGoldenRmc) {
  const NmeaParseResult r = ParseNmeaSentence(kRmc);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.sentence.start, '$');
  EXPECT_EQ(r.sentence.talker, "GP");
  EXPECT_EQ(r.sentence.formatter, "RMC");
  EXPECT_EQ(r.sentence.address(), "GPRMC");
  ASSERT_EQ(r.sentence.fields.size(), 11u);
  EXPECT_EQ(r.sentence.field(1), "123519");
  EXPECT_EQ(r.sentence.field(3), "4807.038");
  EXPECT_EQ(r.sentence.field(11), "W");
  EXPECT_EQ(r.sentence.field(12), "");  // no such field
  EXPECT_FALSE(r.sentence.long_line);
}

TEST(ParseNmeaSentence, AcceptsLineEndsAndLowerCaseHex) {
  EXPECT_TRUE(ParseNmeaSentence(std::string(kRmc) + "\r\n").ok());
  std::string lower = kRmc;
  lower.back() = 'a';
  EXPECT_TRUE(ParseNmeaSentence(lower).ok());
}

TEST(ParseNmeaSentence, KeepsEmptyFields) {
  const NmeaParseResult r = ParseNmeaSentence("$GPRMC,,V,,,,,,,,,,N*53");
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.sentence.fields.size(), 12u);
  EXPECT_EQ(r.sentence.field(1), "");
  EXPECT_EQ(r.sentence.field(2), "V");
  EXPECT_EQ(r.sentence.field(12), "N");
}

TEST(ParseNmeaSentence, EncapsulationAndProprietary) {
  const NmeaParseResult ais = ParseNmeaSentence("!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C");
  ASSERT_TRUE(ais.ok()) << ais.message;
  EXPECT_EQ(ais.sentence.start, '!');
  EXPECT_EQ(ais.sentence.address(), "AIVDM");
  const NmeaParseResult garmin = ParseNmeaSentence("$PGRME,15.0,M,45.0,M,25.0,M*1C");
  ASSERT_TRUE(garmin.ok()) << garmin.message;
  EXPECT_EQ(garmin.sentence.talker, "P");
  EXPECT_EQ(garmin.sentence.formatter, "GRME");
}

TEST(ParseNmeaSentence, BadChecksumNamesBoth) {
  std::string line = kRmc;
  line.back() = 'B';
  const NmeaParseResult r = ParseNmeaSentence(line);
  EXPECT_EQ(r.error, NmeaError::kBadChecksum);
  EXPECT_NE(r.message.find("GPRMC"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("6B"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("6A"), std::string::npos) << r.message;
}

TEST(ParseNmeaSentence, ChecksumNotHex) {
  std::string line = kRmc;
  line.back() = 'G';
  EXPECT_EQ(ParseNmeaSentence(line).error, NmeaError::kBadChecksum);
  EXPECT_EQ(ParseNmeaSentence(std::string(kRmc) + "0").error, NmeaError::kBadChecksum);
}

TEST(ParseNmeaSentence, ChecksumRequired) {
  const std::string rmc = kRmc;
  const std::string no_checksum = rmc.substr(0, rmc.find('*'));
  EXPECT_EQ(ParseNmeaSentence(no_checksum).error, NmeaError::kTruncated);
  EXPECT_EQ(ParseNmeaSentence(rmc.substr(0, rmc.size() - 1)).error, NmeaError::kTruncated);
  const NmeaParseResult half = ParseNmeaSentence(rmc.substr(0, 30));
  EXPECT_EQ(half.error, NmeaError::kTruncated);
  EXPECT_NE(half.message.find("truncated"), std::string::npos) << half.message;
}

TEST(ParseNmeaSentence, BinaryGarbageIsNotPrintable) {
  const std::string garbage("$GP\x00\xff\x13RMC,1*00", 14);
  const NmeaParseResult r = ParseNmeaSentence(garbage);
  EXPECT_EQ(r.error, NmeaError::kNotPrintable);
  EXPECT_NE(r.message.find("0x00"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("column 4"), std::string::npos) << r.message;
}

TEST(ParseNmeaSentence, NeedsStartDelimiter) {
  EXPECT_EQ(ParseNmeaSentence(std::string(kRmc).substr(1)).error, NmeaError::kNoStartDelimiter);
  EXPECT_EQ(ParseNmeaSentence("").error, NmeaError::kNoStartDelimiter);
}

TEST(ParseNmeaSentence, LongLinesAcceptedUpTo128) {
  const NmeaParseResult standard = ParseNmeaSentence(SentenceOfLength(82));
  ASSERT_TRUE(standard.ok()) << standard.message;
  EXPECT_FALSE(standard.sentence.long_line);
  const NmeaParseResult longer = ParseNmeaSentence(SentenceOfLength(83));
  ASSERT_TRUE(longer.ok()) << longer.message;
  EXPECT_TRUE(longer.sentence.long_line);
  EXPECT_TRUE(ParseNmeaSentence(SentenceOfLength(128)).ok());
  EXPECT_EQ(ParseNmeaSentence(SentenceOfLength(129)).error, NmeaError::kTooLong);
}

TEST(ParseNmeaSentence, TenKilobyteLineRejectedWithShortMessage) {
  const std::string line = "$GPRMC," + std::string(10240, '1') + "*00";
  const NmeaParseResult r = ParseNmeaSentence(line);
  EXPECT_EQ(r.error, NmeaError::kTooLong);
  EXPECT_NE(r.message.find("10252 characters"), std::string::npos) << r.message;
  EXPECT_LT(r.message.size(), 200u);
}

TEST(ParseNmeaSentence, AddressMustBeTalkerAndFormatter) {
  EXPECT_EQ(ParseNmeaSentence(FrameNmeaSentence('$', "GP,1")).error, NmeaError::kBadAddress);
  EXPECT_EQ(ParseNmeaSentence(FrameNmeaSentence('$', "gprmc,1")).error, NmeaError::kBadAddress);
  EXPECT_EQ(ParseNmeaSentence(FrameNmeaSentence('$', "GPRMCX,1")).error, NmeaError::kBadAddress);
}

TEST(NmeaErrorName, EveryErrorHasAName) {
  for (int e = 0; e <= static_cast<int>(NmeaError::kAisFragmentLost); ++e) {
    EXPECT_STRNE(NmeaErrorName(static_cast<NmeaError>(e)), "?") << e;
  }
}

}  // namespace
}  // namespace lookout
