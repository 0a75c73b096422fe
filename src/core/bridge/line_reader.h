#pragma once

#include "core/bridge/endpoint.h"

#include <memory>
#include <optional>
#include <string>

namespace lookout {

// Lines of text from one input endpoint (udp, tcp, serial, gpsd, file), without line ends.
class LineReader {
 public:
  virtual ~LineReader() = default;
  // Waits up to `timeout_s` for a line; empty when none came in time. Throws lookout::Error
  // naming the endpoint when the input failed or ended (a closed connection, a file's end).
  virtual std::optional<std::string> ReadLine(double timeout_s) = 0;
};

// Opens the input. Throws lookout::Error naming the URL and why it did not open: a UDP port
// in use, a device that is not there, a refused connection, no gpsd.
std::unique_ptr<LineReader> OpenLineReader(const Endpoint& endpoint);

}  // namespace lookout
