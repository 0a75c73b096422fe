#include "core/nav/nmea_encode.h"

#include "core/nav/nmea_decode.h"
#include "core/util/check.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

template <typename T>
T Decode(const std::string& line) {
  EXPECT_LE(line.size() + 2, 82u) << line;
  const NmeaDecoded d = DecodeNmeaLine(line);
  EXPECT_TRUE(d.ok()) << d.message << " in " << line;
  const T* data = std::get_if<T>(&d.data);
  EXPECT_NE(data, nullptr) << line;
  return data ? *data : T{};
}

TEST(EncodeNmea, RmcRoundTrip) {
  RmcData in;
  in.valid = true;
  in.utc = UtcTime{12, 34, 56.78};
  in.position = LatLon{54.3212345, -10.1234567};
  in.sog_kn = 10.04;
  in.cog_deg = 359.97;
  in.date = UtcDate{2024, 6, 21};
  const std::string line = EncodeRmc(in);
  EXPECT_EQ(line.rfind("$GPRMC,123456.78,A,5419.27407,N,01007.40740,W,10.0,000.0,210624,,,A*", 0),
            0u)
      << line;
  const RmcData out = Decode<RmcData>(line);
  EXPECT_TRUE(out.valid);
  EXPECT_NEAR(out.position->lat_deg, 54.3212345, 1e-7);
  EXPECT_NEAR(out.position->lon_deg, -10.1234567, 1e-7);
  EXPECT_NEAR(out.sog_kn.value(), 10.0, 1e-9);
  EXPECT_NEAR(out.cog_deg.value(), 0.0, 1e-9);
  EXPECT_EQ(out.date->year, 2024);
  EXPECT_NEAR(out.utc->SecondsOfDay(), 12 * 3600 + 34 * 60 + 56.78, 1e-6);
}

TEST(EncodeNmea, InvalidRmcStaysInvalid) {
  RmcData in;
  in.valid = false;
  const RmcData out = Decode<RmcData>(EncodeRmc(in));
  EXPECT_FALSE(out.valid);
  EXPECT_FALSE(out.position);
}

TEST(EncodeNmea, GgaVtgHdtRotRoundTrip) {
  GgaData gga;
  gga.utc = UtcTime{0, 0, 1.0};
  gga.position = LatLon{-33.856789, 151.215432};
  gga.quality = 1;
  gga.satellites = 9;
  gga.hdop = 0.9;
  gga.altitude_m = 21.0;
  const GgaData g = Decode<GgaData>(EncodeGga(gga));
  EXPECT_TRUE(g.valid);
  EXPECT_NEAR(g.position->lat_deg, -33.856789, 1e-7);
  EXPECT_NEAR(g.position->lon_deg, 151.215432, 1e-7);
  EXPECT_EQ(g.satellites.value(), 9);

  VtgData vtg;
  vtg.cog_deg = 45.25;
  vtg.sog_kn = 12.0;
  const VtgData v = Decode<VtgData>(EncodeVtg(vtg));
  EXPECT_NEAR(v.cog_deg.value(), 45.3, 1e-9);
  EXPECT_NEAR(v.sog_kn.value(), 12.0, 1e-9);

  HdtData hdt;
  hdt.heading_deg = 271.44;
  EXPECT_NEAR(Decode<HdtData>(EncodeHdt(hdt)).heading_deg.value(), 271.4, 1e-9);

  RotData rot;
  rot.valid = true;
  rot.rot_deg_per_min = -180.004;
  const RotData r = Decode<RotData>(EncodeRot(rot));
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.rot_deg_per_min.value(), -180.0, 1e-9);
}

TEST(EncodeNmea, BadValuesThrow) {
  RmcData rmc;
  rmc.position = LatLon{95.0, 0.0};
  EXPECT_THROW(EncodeRmc(rmc), Error);
  VtgData vtg;
  vtg.sog_kn = -1.0;
  EXPECT_THROW(EncodeVtg(vtg), Error);
  EXPECT_THROW(EncodeHdt(HdtData{}, "H"), Error);
}

}  // namespace
}  // namespace lookout
