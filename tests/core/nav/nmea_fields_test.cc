#include "core/nav/nmea_fields.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

NmeaSentence Sentence(std::vector<std::string> fields) {
  NmeaSentence s;
  s.talker = "GP";
  s.formatter = "TST";
  s.fields = std::move(fields);
  return s;
}

TEST(NmeaFields, PositionFromDegreesAndMinutes) {
  const NmeaSentence s = Sentence({"4807.038", "N", "01131.000", "E"});
  NmeaFields f(s);
  const std::optional<LatLon> p = f.Position(1);
  ASSERT_TRUE(p) << f.message();
  EXPECT_NEAR(p->lat_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(p->lon_deg, 11.0 + 31.0 / 60.0, 1e-12);
}

TEST(NmeaFields, SouthAndWestAreNegative) {
  const NmeaSentence s = Sentence({"3352.128", "S", "15112.558", "W"});
  NmeaFields f(s);
  const std::optional<LatLon> p = f.Position(1);
  ASSERT_TRUE(p) << f.message();
  EXPECT_NEAR(p->lat_deg, -(33.0 + 52.128 / 60.0), 1e-12);
  EXPECT_NEAR(p->lon_deg, -(151.0 + 12.558 / 60.0), 1e-12);
}

TEST(NmeaFields, EmptyPositionIsNoFixNotAnError) {
  const NmeaSentence s = Sentence({"", "", "", ""});
  NmeaFields f(s);
  EXPECT_FALSE(f.Position(1));
  EXPECT_FALSE(f.failed());
}

TEST(NmeaFields, Latitude95IsOutOfRange) {
  const NmeaSentence s = Sentence({"9500.000", "N", "01131.000", "E"});
  NmeaFields f(s);
  EXPECT_FALSE(f.Position(1));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
  EXPECT_NE(f.message().find("GPTST field 1 (latitude)"), std::string::npos) << f.message();
  EXPECT_NE(f.message().find("95 degrees"), std::string::npos) << f.message();
}

TEST(NmeaFields, SixtyMinutesIsOutOfRange) {
  const NmeaSentence s = Sentence({"4860.000", "N", "01131.000", "E"});
  NmeaFields f(s);
  EXPECT_FALSE(f.Position(1));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
}

TEST(NmeaFields, HemisphereRequiredWithAValue) {
  const NmeaSentence s = Sentence({"4807.038", "", "01131.000", "E"});
  NmeaFields f(s);
  EXPECT_FALSE(f.Position(1));
  EXPECT_EQ(f.error(), NmeaError::kBadField);
  EXPECT_NE(f.message().find("field 2 (latitude hemisphere)"), std::string::npos) << f.message();
}

TEST(NmeaFields, NanAndInfinityAreNotNumbers) {
  for (const char* text : {"NaN", "nan", "inf", "-Infinity", "12a", "1,5"}) {
    const NmeaSentence s = Sentence({text});
    NmeaFields f(s);
    EXPECT_FALSE(f.Number(1, "speed", 0.0, 100.0)) << text;
    EXPECT_EQ(f.error(), NmeaError::kNotANumber) << text;
    EXPECT_NE(f.message().find("not a finite number"), std::string::npos) << f.message();
  }
}

TEST(NmeaFields, NumbersInRangeAndPaddingIgnored) {
  const NmeaSentence s = Sentence({" 12.5", "-3", "", " 7 "});
  NmeaFields f(s);
  EXPECT_DOUBLE_EQ(f.Number(1, "a", 0.0, 100.0).value(), 12.5);
  EXPECT_FALSE(f.Number(3, "empty", 0.0, 1.0));
  EXPECT_EQ(f.Integer(4, "n", 0, 99).value(), 7);
  EXPECT_FALSE(f.failed());
  EXPECT_FALSE(f.Number(2, "b", 0.0, 100.0));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
}

TEST(NmeaFields, FirstErrorIsKept) {
  const NmeaSentence s = Sentence({"x", "NaN", "5"});
  NmeaFields f(s);
  EXPECT_FALSE(f.Letter(1, "status", "AV"));
  const std::string first = f.message();
  EXPECT_FALSE(f.Number(2, "speed", 0.0, 10.0));
  EXPECT_FALSE(f.Integer(3, "count", 0, 10));  // fine, but nothing is read after an error
  EXPECT_EQ(f.error(), NmeaError::kBadField);
  EXPECT_EQ(f.message(), first);
  EXPECT_NE(first.find("\"x\" is not one of A, V"), std::string::npos) << first;
}

TEST(NmeaFields, AngleWraps360) {
  const NmeaSentence s = Sentence({"360.0", "360.1"});
  NmeaFields f(s);
  EXPECT_DOUBLE_EQ(f.Angle(1, "heading").value(), 0.0);
  EXPECT_FALSE(f.Angle(2, "heading"));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
}

TEST(NmeaFields, TimeOfDay) {
  const NmeaSentence s = Sentence({"123519", "235960.25", "240000", "12:35", "1235"});
  NmeaFields f(s);
  const UtcTime t = f.Time(1).value();
  EXPECT_EQ(t.hour, 12);
  EXPECT_EQ(t.minute, 35);
  EXPECT_DOUBLE_EQ(t.second, 19.0);
  EXPECT_DOUBLE_EQ(f.Time(2).value().second, 60.25);  // a leap second
  EXPECT_FALSE(f.Time(3));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
  for (int field : {4, 5}) {
    NmeaFields g(s);
    EXPECT_FALSE(g.Time(field));
    EXPECT_EQ(g.error(), NmeaError::kNotANumber) << field;
  }
}

TEST(NmeaFields, DateWithTwoDigitYear) {
  const NmeaSentence s = Sentence({"230394", "010624", "320124"});
  NmeaFields f(s);
  const UtcDate d = f.Date(1).value();
  EXPECT_EQ(d.year, 1994);
  EXPECT_EQ(d.month, 3);
  EXPECT_EQ(d.day, 23);
  EXPECT_EQ(f.Date(2).value().year, 2024);
  EXPECT_FALSE(f.Date(3));
  EXPECT_EQ(f.error(), NmeaError::kOutOfRange);
}

TEST(NmeaFields, EastWestSigned) {
  const NmeaSentence s = Sentence({"3.1", "W", "1.5", "E", "2.0", ""});
  NmeaFields f(s);
  EXPECT_DOUBLE_EQ(f.EastWest(1, 2, "variation", 180.0).value(), -3.1);
  EXPECT_DOUBLE_EQ(f.EastWest(3, 4, "variation", 180.0).value(), 1.5);
  EXPECT_FALSE(f.EastWest(5, 6, "variation", 180.0));
  EXPECT_EQ(f.error(), NmeaError::kBadField);
}

TEST(NmeaFields, UnitLetters) {
  const NmeaSentence s = Sentence({"T", "", "M"});
  NmeaFields f(s);
  f.Unit(1, "reference", 'T');
  f.Unit(2, "reference", 'T');
  EXPECT_FALSE(f.failed());
  f.Unit(3, "reference", 'T');
  EXPECT_EQ(f.error(), NmeaError::kBadField);
}

TEST(NmeaFields, TextKeepsInnerSpaces) {
  const NmeaSentence s = Sentence({"EVER DIADEM  "});
  const NmeaFields f(s);
  EXPECT_EQ(f.Text(1), "EVER DIADEM");
  EXPECT_EQ(f.Text(2), "");
}

}  // namespace
}  // namespace lookout
