#include "core/nav/target_sentences.h"

#include "core/nav/nmea_decode.h"
#include "core/util/check.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace lookout {
namespace {

UtcTime Utc(int hour, int minute, double second) { return UtcTime{hour, minute, second}; }

// Frames, checks the length and checksum, and decodes a sentence we wrote.
template <typename T>
T ParseBack(const std::string& sentence) {
  EXPECT_LE(sentence.size() + 2, static_cast<size_t>(kNmeaMaxChars)) << sentence;
  const NmeaDecoded d = DecodeNmeaLine(sentence);
  EXPECT_TRUE(d.ok()) << d.message;
  EXPECT_FALSE(d.long_line);
  const T* data = std::get_if<T>(&d.data);
  EXPECT_NE(data, nullptr) << sentence;
  return data ? *data : T{};
}

TtmData IssueExample() {
  TtmData t;
  t.number = 1;
  t.distance_nm = 1.25;
  t.bearing_deg = 45.0;
  t.speed_kn = 12.3;
  t.course_deg = 270.0;
  t.cpa_nm = 0.3;
  t.tcpa_min = 4.5;
  t.name = "CAM01";
  t.status = TargetStatus::kTracking;
  t.utc = Utc(12, 35, 19.0);
  t.acquisition = TargetAcquisition::kAutomatic;
  return t;
}

TEST(EncodeTtm, IssueGoldenSentenceByteForByte) {
  EXPECT_EQ(EncodeTtm(IssueExample()),
            "$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,,123519.00,A*75");
}

TEST(EncodeTtm, ParsedBackFieldByField) {
  TtmData t;
  t.number = 7;
  t.distance_nm = 3.456;
  t.bearing_deg = 123.44;
  t.bearing_true = false;
  t.speed_kn = 15.26;
  t.course_deg = 359.97;  // rounds to 360.0, written as 000.0
  t.cpa_nm = 0.123;
  t.tcpa_min = -2.34;
  t.name = "FISHING BOAT";
  t.status = TargetStatus::kQuery;
  t.utc = Utc(1, 2, 3.456);
  t.acquisition = TargetAcquisition::kManual;
  const std::string sentence = EncodeTtm(t);
  EXPECT_EQ(sentence.substr(0, 43), "$RATTM,07,3.46,123.4,R,15.3,000.0,T,0.12,-2");
  const TtmData back = ParseBack<TtmData>(sentence);
  EXPECT_EQ(back.number, 7);
  EXPECT_NEAR(back.distance_nm, t.distance_nm, 0.005);
  EXPECT_NEAR(back.bearing_deg, t.bearing_deg, 0.05);
  EXPECT_FALSE(back.bearing_true);
  EXPECT_NEAR(back.speed_kn.value(), *t.speed_kn, 0.05);
  EXPECT_DOUBLE_EQ(back.course_deg.value(), 0.0);
  EXPECT_TRUE(back.course_true);
  EXPECT_NEAR(back.cpa_nm.value(), *t.cpa_nm, 0.005);
  EXPECT_NEAR(back.tcpa_min.value(), *t.tcpa_min, 0.05);
  EXPECT_EQ(back.name, "FISHING BOAT");
  EXPECT_EQ(back.status, TargetStatus::kQuery);
  EXPECT_FALSE(back.reference_target);
  EXPECT_NEAR(back.utc->SecondsOfDay(), t.utc->SecondsOfDay(), 0.005);
  EXPECT_EQ(back.acquisition, TargetAcquisition::kManual);
}

TEST(EncodeTtm, MissingValuesAreEmptyFields) {
  TtmData t;
  t.number = 2;
  t.distance_nm = 0.5;
  t.bearing_deg = 90.0;
  t.speed_kn = std::nan("");  // not estimated yet
  const std::string sentence = EncodeTtm(t);
  EXPECT_EQ(sentence.substr(0, sentence.find('*')), "$RATTM,02,0.50,090.0,T,,,T,,,N,,T,,,A");
  const TtmData back = ParseBack<TtmData>(sentence);
  EXPECT_FALSE(back.speed_kn);
  EXPECT_FALSE(back.course_deg);
  EXPECT_FALSE(back.cpa_nm);
  EXPECT_FALSE(back.tcpa_min);
  EXPECT_FALSE(back.utc);
}

TEST(EncodeTtm, DroppedTrackIsStatusLAtDistanceZero) {
  const std::string sentence = EncodeTtm(DroppedTargetTtm(12, "CAM12", Utc(23, 59, 59.999)));
  const TtmData back = ParseBack<TtmData>(sentence);
  EXPECT_EQ(back.status, TargetStatus::kLost);
  EXPECT_DOUBLE_EQ(back.distance_nm, 0.0);
  EXPECT_EQ(back.name, "CAM12");
  // 23:59:59.999 rounds to the next day's 00:00:00.00, never to "60.00".
  EXPECT_NE(sentence.find(",000000.00,"), std::string::npos) << sentence;
}

TEST(EncodeTtm, NameCutToTwentyAndToTheSentenceLimit) {
  TtmData t;
  t.distance_nm = 0.5;
  t.name = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  EXPECT_EQ(ParseBack<TtmData>(EncodeTtm(t)).name, "ABCDEFGHIJKLMNOPQRST");
  // With all fields filled a name has 15 characters before the sentence reaches 82.
  t = IssueExample();
  t.name = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  const std::string full = EncodeTtm(t);
  EXPECT_EQ(full.size() + 2, static_cast<size_t>(kNmeaMaxChars)) << full;
  EXPECT_EQ(ParseBack<TtmData>(full).name, "ABCDEFGHIJKLMNO");
  // The widest numbers the fields carry leave less room.
  t.distance_nm = 999.99;
  t.speed_kn = 999.9;
  t.cpa_nm = 999.99;
  t.tcpa_min = -9999.9;
  t.bearing_true = false;
  const std::string wide = EncodeTtm(t);
  EXPECT_LE(wide.size() + 2, static_cast<size_t>(kNmeaMaxChars)) << wide;
  const std::string name = ParseBack<TtmData>(wide).name;
  EXPECT_GE(name.size(), 5u);
  EXPECT_LT(name.size(), 20u);
  EXPECT_EQ(t.name.substr(0, name.size()), name);
}

TEST(EncodeTtm, ReservedCharactersLeaveTheName) {
  TtmData t = IssueExample();
  t.name = "A,B*C$D!E\\F";
  EXPECT_EQ(ParseBack<TtmData>(EncodeTtm(t)).name, "A_B_C_D_E_F");
}

TEST(EncodeTtm, AnglesWrapped) {
  TtmData t = IssueExample();
  t.bearing_deg = -10.0;
  t.course_deg = 725.0;
  const TtmData back = ParseBack<TtmData>(EncodeTtm(t));
  EXPECT_DOUBLE_EQ(back.bearing_deg, 350.0);
  EXPECT_DOUBLE_EQ(back.course_deg.value(), 5.0);
}

TEST(EncodeTtm, HugeTcpaLeftEmpty) {
  TtmData t = IssueExample();
  t.tcpa_min = 1e7;
  EXPECT_FALSE(ParseBack<TtmData>(EncodeTtm(t)).tcpa_min);
}

TEST(EncodeTtm, TalkerConfigurable) {
  TargetSentenceOptions options;
  options.talker = "LK";
  EXPECT_EQ(EncodeTtm(IssueExample(), options).substr(0, 7), "$LKTTM,");
  options.talker = "R";
  EXPECT_THROW(options.Check(), Error);
  options.talker = "ra";
  EXPECT_THROW(EncodeTtm(IssueExample(), options), Error);
}

TEST(EncodeTtm, ValuesTheFieldsCannotCarryThrow) {
  TtmData t = IssueExample();
  t.number = 100;
  EXPECT_THROW(EncodeTtm(t), Error);
  t.number = -1;
  EXPECT_THROW(EncodeTtm(t), Error);
  t = IssueExample();
  t.distance_nm = std::nan("");
  EXPECT_THROW(EncodeTtm(t), Error);
  t.distance_nm = 1000.0;
  EXPECT_THROW(EncodeTtm(t), Error);
  t = IssueExample();
  t.speed_kn = -1.0;
  EXPECT_THROW(EncodeTtm(t), Error);
}

TllData AlphaExample() {
  // OpenCPN's TLL example target, "$RATLL,01,5603.370,N,01859.976,E,ALPHA,015200.36,T,*75".
  TllData t;
  t.number = 1;
  t.position = LatLon{56.0 + 3.37 / 60.0, 18.0 + 59.976 / 60.0};
  t.name = "ALPHA";
  t.utc = Utc(1, 52, 0.36);
  t.status = TargetStatus::kTracking;
  return t;
}

TEST(EncodeTll, OpenCpnExampleWithFourDecimals) {
  EXPECT_EQ(EncodeTll(AlphaExample()),
            FrameNmeaSentence('$', "RATLL,01,5603.3700,N,01859.9760,E,ALPHA,015200.36,T,"));
}

TEST(EncodeTll, ParsedBackFieldByField) {
  TllData t = AlphaExample();
  t.number = 42;
  t.position = LatLon{-33.5 - 0.00001, -151.25};
  t.status = TargetStatus::kLost;
  t.name = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  const std::string sentence = EncodeTll(t);
  EXPECT_NE(sentence.find(",3330.0006,S,15115.0000,W,"), std::string::npos) << sentence;
  const TllData back = ParseBack<TllData>(sentence);
  EXPECT_EQ(back.number, 42);
  EXPECT_NEAR(back.position.lat_deg, t.position.lat_deg, 1e-4 / 60.0);
  EXPECT_NEAR(back.position.lon_deg, t.position.lon_deg, 1e-4 / 60.0);
  EXPECT_EQ(back.name, "ABCDEFGHIJKLMNOPQRST");
  EXPECT_NEAR(back.utc->SecondsOfDay(), t.utc->SecondsOfDay(), 0.005);
  EXPECT_EQ(back.status, TargetStatus::kLost);
  EXPECT_FALSE(back.reference_target);
}

TEST(EncodeTll, PositionOffTheGlobeThrows) {
  TllData t = AlphaExample();
  t.position.lat_deg = 90.5;
  EXPECT_THROW(EncodeTll(t), Error);
  t = AlphaExample();
  t.position.lon_deg = std::nan("");
  EXPECT_THROW(EncodeTll(t), Error);
  t.position.lon_deg = 180.0;
  EXPECT_NE(EncodeTll(t).find(",18000.0000,E,"), std::string::npos);
}

}  // namespace
}  // namespace lookout
