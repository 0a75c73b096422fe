#include "core/nav/nmea_decode.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// Real-world examples (the NMEA references' well-known ones) keep their own checksums; those
// marked "checksum computed" were written for these tests and checksummed separately.

template <typename T>
T Decode(const std::string& line) {
  const NmeaDecoded d = DecodeNmeaLine(line);
  EXPECT_TRUE(d.ok()) << d.message;
  const T* data = std::get_if<T>(&d.data);
  EXPECT_NE(data, nullptr) << line;
  return data ? *data : T{};
}

NmeaDecoded Fails(const std::string& line, NmeaError error) {
  const NmeaDecoded d = DecodeNmeaLine(line);
  EXPECT_EQ(d.error, error) << line << ": " << d.message;
  EXPECT_FALSE(d.message.empty());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(d.data));
  return d;
}

TEST(DecodeRmc, GoldenSentence) {
  const RmcData d =
      Decode<RmcData>("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
  EXPECT_TRUE(d.valid);
  ASSERT_TRUE(d.utc);
  EXPECT_DOUBLE_EQ(d.utc->SecondsOfDay(), 12 * 3600 + 35 * 60 + 19);
  ASSERT_TRUE(d.position);
  EXPECT_NEAR(d.position->lat_deg, 48.1173, 1e-9);
  EXPECT_NEAR(d.position->lon_deg, 11.0 + 31.0 / 60.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.sog_kn.value(), 22.4);
  EXPECT_DOUBLE_EQ(d.cog_deg.value(), 84.4);
  EXPECT_EQ(d.date->year, 1994);
  EXPECT_EQ(d.date->month, 3);
  EXPECT_EQ(d.date->day, 23);
  EXPECT_DOUBLE_EQ(d.magnetic_variation_deg.value(), -3.1);  // west
  EXPECT_EQ(d.mode, 0);
}

TEST(DecodeRmc, StatusVoidAndModeNotValid) {
  const RmcData empty = Decode<RmcData>("$GPRMC,,V,,,,,,,,,,N*53");
  EXPECT_FALSE(empty.valid);
  EXPECT_FALSE(empty.position);
  EXPECT_EQ(empty.mode, 'N');
}

TEST(DecodeRmc, WrongFieldCountNamed) {
  // checksum computed
  const NmeaDecoded d = Fails("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394*11",
                              NmeaError::kWrongFieldCount);
  EXPECT_EQ(d.message, "GPRMC has 9 fields, expected 11 to 13");
}

TEST(DecodeRmc, Latitude95Named) {
  // checksum computed
  const NmeaDecoded d =
      Fails("$GPRMC,123519,A,9500.000,N,01131.000,E,022.4,084.4,230394,003.1,W*66",
            NmeaError::kOutOfRange);
  EXPECT_NE(d.message.find("GPRMC field 3 (latitude)"), std::string::npos) << d.message;
}

TEST(DecodeGga, GoldenSentence) {
  const GgaData d =
      Decode<GgaData>("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47");
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.quality, 1);
  EXPECT_EQ(d.satellites.value(), 8);
  EXPECT_DOUBLE_EQ(d.hdop.value(), 0.9);
  EXPECT_DOUBLE_EQ(d.altitude_m.value(), 545.4);
  EXPECT_NEAR(d.position->lat_deg, 48.1173, 1e-9);
}

TEST(DecodeGga, QualityZeroIsInvalid) {
  const GgaData d = Decode<GgaData>("$GPGGA,123519,,,,,0,00,,,M,,M,,*6B");  // checksum computed
  EXPECT_FALSE(d.valid);
  EXPECT_FALSE(d.position);
}

TEST(DecodeGll, GoldenSentence) {
  const GllData d = Decode<GllData>("$GPGLL,4916.45,N,12311.12,W,225444,A,*1D");
  EXPECT_TRUE(d.valid);
  EXPECT_NEAR(d.position->lat_deg, 49.0 + 16.45 / 60.0, 1e-9);
  EXPECT_NEAR(d.position->lon_deg, -(123.0 + 11.12 / 60.0), 1e-9);
  EXPECT_EQ(d.utc->hour, 22);
}

TEST(DecodeVtg, GoldenSentence) {
  const VtgData d = Decode<VtgData>("$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48");
  EXPECT_TRUE(d.valid);
  EXPECT_DOUBLE_EQ(d.cog_deg.value(), 54.7);
  EXPECT_DOUBLE_EQ(d.cog_magnetic_deg.value(), 34.4);
  EXPECT_DOUBLE_EQ(d.sog_kn.value(), 5.5);
}

TEST(DecodeVtg, ModeNotValidAndSpeedFromKmh) {
  // checksums computed
  EXPECT_FALSE(Decode<VtgData>("$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,N*2A").valid);
  const VtgData kmh = Decode<VtgData>("$GPVTG,,T,,M,,N,18.52,K,A*03");
  EXPECT_NEAR(kmh.sog_kn.value(), 10.0, 1e-12);
  EXPECT_FALSE(kmh.cog_deg);
}

TEST(DecodeHdt, HeadingAndNan) {
  EXPECT_DOUBLE_EQ(Decode<HdtData>("$HEHDT,274.07,T*19").heading_deg.value(), 274.07);
  const NmeaDecoded nan = Fails("$HEHDT,NaN,T*60", NmeaError::kNotANumber);  // checksum computed
  EXPECT_NE(nan.message.find("HEHDT field 1 (heading)"), std::string::npos) << nan.message;
}

TEST(DecodeHdg, DeviationAndVariationGiveTrueHeading) {
  const HdgData golden = Decode<HdgData>("$HCHDG,98.3,0.0,E,12.6,W*57");
  EXPECT_NEAR(golden.heading_deg.value(), 98.3 - 12.6, 1e-12);
  // checksum computed: 1.5 E deviation, 12.6 W variation
  const HdgData d = Decode<HdgData>("$HCHDG,98.3,1.5,E,12.6,W*53");
  EXPECT_NEAR(d.magnetic_heading_deg.value(), 99.8, 1e-12);
  EXPECT_NEAR(d.heading_deg.value(), 87.2, 1e-12);
  // No deviation: the sensor is compensated; no variation: no true heading.
  const HdgData bare = Decode<HdgData>("$HCHDG,98.3,,,,*70");
  EXPECT_DOUBLE_EQ(bare.magnetic_heading_deg.value(), 98.3);
  EXPECT_FALSE(bare.heading_deg);
}

TEST(DecodeThs, ModeVIsInvalid) {
  // checksums computed
  const ThsData ok = Decode<ThsData>("$HETHS,2.3,A*2C");
  EXPECT_TRUE(ok.valid);
  EXPECT_DOUBLE_EQ(ok.heading_deg.value(), 2.3);
  EXPECT_FALSE(Decode<ThsData>("$HETHS,2.3,V*3B").valid);
}

TEST(DecodeRot, SignAndStatus) {
  // checksums computed
  const RotData port = Decode<RotData>("$HEROT,-3.5,A*00");
  EXPECT_TRUE(port.valid);
  EXPECT_DOUBLE_EQ(port.rot_deg_per_min.value(), -3.5);
  EXPECT_FALSE(Decode<RotData>("$HEROT,1.0,V*3D").valid);
}

TEST(DecodeOsd, OverGroundOrThroughWater) {
  // checksums computed
  const OsdData p = Decode<OsdData>("$RAOSD,35.1,A,36.0,P,10.2,P,15.3,0.1,N*41");
  EXPECT_TRUE(p.heading_valid);
  EXPECT_DOUBLE_EQ(p.heading_deg.value(), 35.1);
  EXPECT_TRUE(p.over_ground());
  EXPECT_DOUBLE_EQ(p.speed_kn.value(), 10.2);
  EXPECT_DOUBLE_EQ(p.set_deg.value(), 15.3);
  const OsdData w = Decode<OsdData>("$RAOSD,35.1,V,36.0,W,18.9,W,,,K*66");
  EXPECT_FALSE(w.heading_valid);
  EXPECT_FALSE(w.over_ground());
  EXPECT_NEAR(w.speed_kn.value(), 18.9 / 1.852, 1e-12);  // km/h
}

TEST(DecodeZda, GoldenSentence) {
  const ZdaData d = Decode<ZdaData>("$GPZDA,201530.00,04,07,2002,00,00*60");
  EXPECT_EQ(d.utc->hour, 20);
  EXPECT_EQ(d.utc->minute, 15);
  EXPECT_EQ(d.date->year, 2002);
  EXPECT_EQ(d.date->month, 7);
  EXPECT_EQ(d.date->day, 4);
  EXPECT_EQ(d.zone_hours.value(), 0);
}

TEST(DecodeTtm, IssueGoldenSentence) {
  const TtmData t =
      Decode<TtmData>("$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,,123519.00,A*75");
  EXPECT_EQ(t.number, 1);
  EXPECT_DOUBLE_EQ(t.distance_nm, 1.25);
  EXPECT_DOUBLE_EQ(t.bearing_deg, 45.0);
  EXPECT_TRUE(t.bearing_true);
  EXPECT_DOUBLE_EQ(t.speed_kn.value(), 12.3);
  EXPECT_DOUBLE_EQ(t.course_deg.value(), 270.0);
  EXPECT_TRUE(t.course_true);
  EXPECT_DOUBLE_EQ(t.cpa_nm.value(), 0.3);
  EXPECT_DOUBLE_EQ(t.tcpa_min.value(), 4.5);
  EXPECT_EQ(t.name, "CAM01");
  EXPECT_EQ(t.status, TargetStatus::kTracking);
  EXPECT_FALSE(t.reference_target);
  EXPECT_DOUBLE_EQ(t.utc->SecondsOfDay(), 12 * 3600 + 35 * 60 + 19);
  EXPECT_EQ(t.acquisition, TargetAcquisition::kAutomatic);
}

TEST(DecodeTtm, OlderThirteenFieldsAndRadarPiPadding) {
  // checksums computed
  const TtmData old = Decode<TtmData>("$RATTM,01,1.25,045.0,T,12.3,270.0,T,0.30,4.5,N,CAM01,T,*17");
  EXPECT_FALSE(old.utc);
  // radar_pi pads the number, leaves CPA, TCPA and the bearing reference blank.
  const TtmData pi =
      Decode<TtmData>("$RATTM, 1,0.500000,45.000000,,10.00,90.0,T, , ,N,ARPA 1,T, *12");
  EXPECT_EQ(pi.number, 1);
  EXPECT_TRUE(pi.bearing_true);
  EXPECT_FALSE(pi.cpa_nm);
  EXPECT_EQ(pi.name, "ARPA 1");
}

TEST(DecodeTll, OpenCpnExample) {
  const TllData t = Decode<TllData>("$RATLL,01,5603.370,N,01859.976,E,ALPHA,015200.36,T,*75");
  EXPECT_EQ(t.number, 1);
  EXPECT_NEAR(t.position.lat_deg, 56.0 + 3.37 / 60.0, 1e-9);
  EXPECT_NEAR(t.position.lon_deg, 18.0 + 59.976 / 60.0, 1e-9);
  EXPECT_EQ(t.name, "ALPHA");
  EXPECT_NEAR(t.utc->second, 0.36, 1e-9);
  EXPECT_EQ(t.status, TargetStatus::kTracking);
}

TEST(DecodeNmeaSentence, TalkerNotChecked) {
  EXPECT_DOUBLE_EQ(Decode<HdtData>("$XXHDT,12.5,T*14").heading_deg.value(), 12.5);
}

TEST(DecodeNmeaSentence, UnknownAndProprietaryAreUnknown) {
  Fails("$GPGSV,1,1,00*79", NmeaError::kUnknownSentence);
  Fails("$PGRME,15.0,M,45.0,M,25.0,M*1C", NmeaError::kUnknownSentence);
  Fails("!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C", NmeaError::kUnknownSentence);
}

TEST(DecodeNmeaLine, PassesFramingErrorsOn) {
  Fails("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6B",
        NmeaError::kBadChecksum);
  Fails("$GPRMC,123519,A,4807.038,N,01131.0", NmeaError::kTruncated);
}

TEST(DecodedNmeaFormatters, TheTable) {
  const std::vector<std::string> names = DecodedNmeaFormatters();
  for (const char* name :
       {"RMC", "GGA", "GLL", "VTG", "HDT", "HDG", "THS", "ROT", "OSD", "ZDA", "TTM", "TLL"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

}  // namespace
}  // namespace lookout
