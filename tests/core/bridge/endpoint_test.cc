// Endpoint URLs: every kind parsed, defaults, and bad ones named.
#include "core/bridge/endpoint.h"

#include "core/util/check.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(ParseEndpoint, EveryKind) {
  Endpoint e = ParseEndpoint("udp://:10110");
  EXPECT_EQ(e.kind, EndpointKind::kUdp);
  EXPECT_EQ(e.host, "");
  EXPECT_EQ(e.port, 10110);
  e = ParseEndpoint("udp://192.168.1.255:10110");
  EXPECT_EQ(e.host, "192.168.1.255");
  e = ParseEndpoint("tcp://mux.local:2000");
  EXPECT_EQ(e.kind, EndpointKind::kTcp);
  EXPECT_EQ(e.host, "mux.local");
  EXPECT_EQ(e.port, 2000);
  e = ParseEndpoint("tcp-server://:10111");
  EXPECT_EQ(e.kind, EndpointKind::kTcpServer);
  EXPECT_EQ(e.port, 10111);
  e = ParseEndpoint("gpsd://");
  EXPECT_EQ(e.kind, EndpointKind::kGpsd);
  EXPECT_EQ(e.host, "localhost");
  EXPECT_EQ(e.port, 2947);
  e = ParseEndpoint("serial:///dev/ttyUSB0?baud=38400");
  EXPECT_EQ(e.kind, EndpointKind::kSerial);
  EXPECT_EQ(e.path, "/dev/ttyUSB0");
  EXPECT_EQ(e.baud, 38400);
  EXPECT_EQ(ParseEndpoint("serial:///dev/ttyS1").baud, 4800);
  e = ParseEndpoint("file:logs/nav.nmea");
  EXPECT_EQ(e.kind, EndpointKind::kFile);
  EXPECT_EQ(e.path, "logs/nav.nmea");
}

TEST(ParseEndpoint, BadOnesAreNamed) {
  const std::pair<const char*, const char*> bad[] = {
      {"udp://:99999", "port"},
      {"udp://host", "no port"},
      {"tcp://:2000", "needs a host"},
      {"serial:///dev/ttyUSB0?baud=1234", "baud rate"},
      {"serial://?baud=4800", "device"},
      {"http://x", "not a navigation endpoint"},
      {"serial:///dev/x?parity=n", "unknown option"}};
  for (const auto& [url, word] : bad) {
    try {
      ParseEndpoint(url);
      ADD_FAILURE() << url << " parsed";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(url), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  }
}

TEST(ParseEndpoint, AControlCharacterIsNamedNotCutAt) {
  // Found by fuzzing (tests/fuzz): strtol stopped at the NUL and took port 2000.
  try {
    ParseEndpoint(std::string("udp://:2000\0x", 13));
    ADD_FAILURE() << "parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("udp://:2000\\x00x': a control character at position 12"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lookout
