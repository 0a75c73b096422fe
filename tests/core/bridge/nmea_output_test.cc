// Sentences out and back in on loopback: UDP, a TCP server with a client, a file; inputs that
// cannot open are named.
#include "core/bridge/nmea_output.h"

#include "core/bridge/line_reader.h"
#include "core/util/check.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";
const char* kHdt = "$HEHDT,274.07,T*19";

// A free port on loopback, from a port the test's process id picks (tests run in parallel).
int PortFor(int offset) { return 20000 + (getpid() * 7 + offset) % 20000; }

TEST(NmeaOutput, UdpToAUdpInput) {
  const int port = PortFor(1);
  auto input = OpenLineReader(ParseEndpoint("udp://127.0.0.1:" + std::to_string(port)));
  auto output = OpenNmeaOutput(ParseEndpoint("udp://127.0.0.1:" + std::to_string(port)));
  output->Send(kRmc);
  output->Send(kHdt);
  EXPECT_EQ(input->ReadLine(2.0).value_or(""), kRmc);
  EXPECT_EQ(input->ReadLine(2.0).value_or(""), kHdt);
  EXPECT_EQ(output->status().sentences, 2);
  EXPECT_EQ(output->status().failed, 0);
}

TEST(NmeaOutput, UdpPortInUseIsNamed) {
  const std::string url = "udp://127.0.0.1:" + std::to_string(PortFor(2));
  auto first = OpenLineReader(ParseEndpoint(url));
  try {
    OpenLineReader(ParseEndpoint(url));
    FAIL() << "the port opened twice";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(url), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another program"), std::string::npos) << e.what();
  }
}

TEST(NmeaOutput, TcpServerToATcpInput) {
  const int port = PortFor(3);
  auto server = OpenNmeaOutput(ParseEndpoint("tcp-server://127.0.0.1:" + std::to_string(port)));
  auto client = OpenLineReader(ParseEndpoint("tcp://127.0.0.1:" + std::to_string(port)));
  // The server takes new clients when it sends: the first sentence may find none connected
  // yet only if the connection is not accepted by then; it is, connect() returned.
  server->Send(kRmc);
  server->Send(kHdt);
  EXPECT_EQ(server->status().clients, 1);
  EXPECT_EQ(client->ReadLine(2.0).value_or(""), kRmc);
  EXPECT_EQ(client->ReadLine(2.0).value_or(""), kHdt);
  client.reset();  // the client goes: the server drops it at its next sentences
  for (int i = 0; i < 3; ++i) server->Send(kHdt);
  EXPECT_EQ(server->status().clients, 0);
}

TEST(NmeaOutput, TcpServerTakesAtMostItsClients) {
  const int port = PortFor(5);
  auto server = OpenNmeaOutput(ParseEndpoint("tcp-server://127.0.0.1:" + std::to_string(port)));
  std::vector<std::unique_ptr<LineReader>> clients;
  for (int i = 0; i < kMaxNmeaClients + 3; ++i) {
    clients.push_back(OpenLineReader(ParseEndpoint("tcp://127.0.0.1:" + std::to_string(port))));
  }
  server->Send(kRmc);
  EXPECT_EQ(server->status().clients, kMaxNmeaClients);
  EXPECT_EQ(server->status().refused, 3);
  EXPECT_EQ(clients.front()->ReadLine(2.0).value_or(""), kRmc);
}

TEST(NmeaOutput, FileAppendsWithLineEnds) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("out_" + std::to_string(getpid()) + ".nmea"))
          .string();
  {
    auto file = OpenNmeaOutput(ParseEndpoint("file:" + path));
    file->Send(kRmc);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, std::string(kRmc) + "\r\n");
  auto reader = OpenLineReader(ParseEndpoint("file:" + path));
  EXPECT_EQ(reader->ReadLine(0.0).value_or(""), kRmc);
  EXPECT_THROW(reader->ReadLine(0.0), Error);  // the end of a file ends the input
  std::filesystem::remove(path);
}

TEST(LineReader, MissingInputsAreNamed) {
  const std::pair<std::string, std::string> bad[] = {
      {"serial:///dev/ttyLOOKOUT_NONE", "/dev/ttyLOOKOUT_NONE"},
      {"tcp://127.0.0.1:" + std::to_string(PortFor(4)), "cannot connect"},
      {"file:no/such/nav.nmea", "cannot read"},
      {"tcp-server://:10110", "output"}};
  for (const auto& [url, word] : bad) {
    try {
      OpenLineReader(ParseEndpoint(url));
      ADD_FAILURE() << url << " opened";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace lookout
