#pragma once

#include <string>

namespace lookout {

// Where NMEA sentences come from or go to, by URL:
//   udp://[BIND]:PORT          inputs: datagrams received on PORT (the NMEA-over-IP 10110)
//   udp://HOST:PORT            outputs: datagrams sent to HOST (a broadcast address allowed)
//   tcp://HOST:PORT            inputs: a multiplexer or Signal K server's NMEA 0183 stream
//   tcp-server://[BIND]:PORT   outputs: a server that clients such as OpenCPN connect to
//   serial:///dev/ttyUSB0?baud=38400   inputs (termios; 4800 by default, the NMEA rate)
//   gpsd://HOST:PORT           inputs: gpsd's NMEA through libgps (localhost:2947 by default)
//   file:PATH                  inputs: a log, one sentence per line; outputs: appended to PATH
enum class EndpointKind { kUdp, kTcp, kTcpServer, kSerial, kGpsd, kFile };

struct Endpoint {
  EndpointKind kind = EndpointKind::kUdp;
  std::string url;   // as given, for messages
  std::string host;  // empty: any address (inputs, servers)
  int port = 0;
  std::string path;  // serial device or file
  int baud = 4800;
};

// Parses a URL as above. Throws lookout::Error naming the URL and what is wrong with it.
Endpoint ParseEndpoint(const std::string& url);

}  // namespace lookout
