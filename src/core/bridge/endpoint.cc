#include "core/bridge/endpoint.h"

#include "core/util/check.h"
#include "core/util/untrusted_text.h"

#include <cstdlib>
#include <set>

namespace lookout {
namespace {

int ParseNumber(const std::string& text, const std::string& url, const char* what, int lo, int hi) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  LOOKOUT_CHECK(!text.empty() && *end == '\0' && value >= lo && value <= hi)
      << url << ": " << what << " '" << text << "' is not a number in " << lo << ".." << hi;
  return static_cast<int>(value);
}

// "HOST:PORT" or ":PORT" (host empty).
void ParseHostPort(const std::string& rest, Endpoint* e, int default_port) {
  const size_t colon = rest.rfind(':');
  if (colon == std::string::npos) {
    e->host = rest;
    LOOKOUT_CHECK(default_port > 0) << e->url << ": no port (write HOST:PORT or :PORT)";
    e->port = default_port;
    return;
  }
  e->host = rest.substr(0, colon);
  e->port = ParseNumber(rest.substr(colon + 1), e->url, "port", 1, 65535);
}

}  // namespace

Endpoint ParseEndpoint(const std::string& url) {
  // Found by fuzzing (tests/fuzz): a NUL cut the text strtol and the messages saw.
  const size_t control = FirstControlCharacter(url);
  LOOKOUT_CHECK(control == std::string::npos)
      << "'" << PrintableText(url) << "': a control character at position " << control + 1
      << " (not a navigation endpoint)";
  Endpoint e;
  e.url = url;
  const auto starts = [&](const char* prefix) { return url.rfind(prefix, 0) == 0; };
  if (starts("udp://")) {
    e.kind = EndpointKind::kUdp;
    ParseHostPort(url.substr(6), &e, 0);
  } else if (starts("tcp-server://")) {
    e.kind = EndpointKind::kTcpServer;
    ParseHostPort(url.substr(13), &e, 0);
  } else if (starts("tcp://")) {
    e.kind = EndpointKind::kTcp;
    ParseHostPort(url.substr(6), &e, 0);
    LOOKOUT_CHECK(!e.host.empty()) << url << ": tcp:// needs a host (tcp://HOST:PORT)";
  } else if (starts("gpsd://")) {
    e.kind = EndpointKind::kGpsd;
    ParseHostPort(url.substr(7), &e, 2947);
    if (e.host.empty()) e.host = "localhost";
  } else if (starts("serial://")) {
    e.kind = EndpointKind::kSerial;
    std::string rest = url.substr(9);
    const size_t query = rest.find('?');
    if (query != std::string::npos) {
      const std::string option = rest.substr(query + 1);
      LOOKOUT_CHECK(option.rfind("baud=", 0) == 0)
          << url << ": unknown option '" << option << "' (serial takes ?baud=N)";
      e.baud = ParseNumber(option.substr(5), url, "baud rate", 1, 4000000);
      static const std::set<int> kRates = {4800, 9600, 19200, 38400, 57600, 115200, 230400};
      LOOKOUT_CHECK(kRates.count(e.baud) > 0)
          << url << ": baud rate " << e.baud
          << " is not one of 4800, 9600, 19200, 38400, 57600, 115200, 230400";
      rest = rest.substr(0, query);
    }
    e.path = rest;
    LOOKOUT_CHECK(!e.path.empty()) << url << ": no device (serial:///dev/ttyUSB0)";
  } else if (starts("file:")) {
    e.kind = EndpointKind::kFile;
    e.path = url.substr(5);
    if (e.path.rfind("//", 0) == 0) e.path = e.path.substr(2);
    LOOKOUT_CHECK(!e.path.empty()) << url << ": no file name (file:PATH)";
  } else {
    throw Error(url + ": not a navigation endpoint (udp://, tcp://, tcp-server://, serial://, " +
                "gpsd://, file:)");
  }
  return e;
}

}  // namespace lookout
