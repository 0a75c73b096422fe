#pragma once

#include "core/bridge/endpoint.h"

#include <memory>
#include <string>

namespace lookout {

// What an output did so far, for its status line.
struct NmeaOutputStatus {
  std::string url;
  long sentences = 0;  // handed to Send()
  long failed = 0;     // not delivered (a send error; a client too slow, dropped)
  int clients = 0;     // tcp-server: connected now
  long refused = 0;    // tcp-server: connections closed at once, kMaxNmeaClients already in
  std::string error;   // the last failure
};

// A tcp-server takes this many clients at most (chart plotters, a multiplexer, a VDR): a host
// on the ship's network that opens connections without end cannot use up descriptors.
inline constexpr int kMaxNmeaClients = 16;

// Where Lookout's sentences go: udp://HOST:PORT (unicast or broadcast), tcp-server://[BIND]:PORT
// (clients such as OpenCPN connect; a client that does not keep up is dropped, never waited
// for), file:PATH (appended, flushed per sentence). Not thread-safe: one sending thread.
class NmeaOutput {
 public:
  virtual ~NmeaOutput() = default;
  // Sends one sentence (without line end; CR LF is added). Never blocks on a slow receiver;
  // failures are counted in status(), never thrown.
  virtual void Send(const std::string& sentence) = 0;
  virtual NmeaOutputStatus status() const = 0;
};

// Opens the output. Throws lookout::Error naming the URL and why: a port in use, a file that
// cannot be written, an input-only endpoint.
std::unique_ptr<NmeaOutput> OpenNmeaOutput(const Endpoint& endpoint);

}  // namespace lookout
