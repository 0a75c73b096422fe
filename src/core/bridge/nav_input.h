#pragma once

#include "core/bridge/endpoint.h"
#include "core/nav/nav_decoder.h"

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace lookout {

struct NavInputOptions {
  double first_retry_s = 0.5;  // after a failure; doubles up to max_retry_s, as the cameras do
  double max_retry_s = 8.0;
  double poll_s = 0.1;  // how often the thread looks at the stop request while waiting
};

// What an input did so far, for its status line.
struct NavInputSnapshot {
  std::string url;
  bool connected = false;
  bool finished = false;    // a file input read to its end: not opened again
  std::string error;        // why it is not connected, or the last failure
  double retry_at_s = 0.0;  // when it is tried again (steady clock), while not connected
  long lines = 0;
  long reconnects = 0;
  double last_line_s = -1.0;  // receive time of the last line; -1: none yet
  NavInputStatus decoded;     // what the lines were (bad checksums, AIS, ...)
};

// One navigation input on its own thread: opens the endpoint, reads lines, stamps each with
// the steady clock the cameras' capture times use, decodes it and hands it to `sink` (on the
// input's thread). A failure or an end closes it and it is opened again after a back-off; a
// bad line is counted and named, never fatal. A file is read once.
class NavInput {
 public:
  using Sink = std::function<void(const NavLine& line, const std::string& text, double time_s)>;

  NavInput(Endpoint endpoint, Sink sink, NavInputOptions options = {});
  ~NavInput();  // stops and joins
  NavInput(const NavInput&) = delete;
  NavInput& operator=(const NavInput&) = delete;

  void Start();
  void Stop();
  // Thread-safe, short lock.
  NavInputSnapshot status() const;

 private:
  void Run();

  Endpoint endpoint_;
  Sink sink_;
  NavInputOptions options_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  NavInputSnapshot status_;
  NavDecoder decoder_;  // input thread only
};

// Seconds on the steady clock (CLOCK_MONOTONIC), the live cameras' clock.
double SteadyNowS();

}  // namespace lookout
