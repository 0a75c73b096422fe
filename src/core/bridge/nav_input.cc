#include "core/bridge/nav_input.h"

#include "core/bridge/line_reader.h"
#include "core/util/check.h"

#include <algorithm>
#include <chrono>

namespace lookout {

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

NavInput::NavInput(Endpoint endpoint, Sink sink, NavInputOptions options)
    : endpoint_(std::move(endpoint)), sink_(std::move(sink)), options_(options) {
  status_.url = endpoint_.url;
}

NavInput::~NavInput() { Stop(); }

void NavInput::Start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { Run(); });
}

void NavInput::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

NavInputSnapshot NavInput::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void NavInput::Run() {
  double retry_s = options_.first_retry_s;
  while (!stop_) {
    try {
      std::unique_ptr<LineReader> reader = OpenLineReader(endpoint_);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        status_.connected = true;
        status_.error.clear();
      }
      retry_s = options_.first_retry_s;
      while (!stop_) {
        const std::optional<std::string> text = reader->ReadLine(options_.poll_s);
        if (!text) continue;
        const double now = SteadyNowS();
        const NavLine line = decoder_.Decode(*text, now);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++status_.lines;
          status_.last_line_s = now;
          status_.decoded = decoder_.status();
        }
        if (sink_) sink_(line, *text, now);
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (endpoint_.kind == EndpointKind::kFile && status_.connected) {
        status_.connected = false;
        status_.finished = true;
        return;
      }
      if (status_.connected) ++status_.reconnects;
      status_.connected = false;
      status_.error = e.what();
      status_.retry_at_s = SteadyNowS() + retry_s;
    }
    // Back off, looking at the stop request every poll.
    const double until = SteadyNowS() + retry_s;
    while (!stop_ && SteadyNowS() < until) {
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_s));
    }
    retry_s = std::min(options_.max_retry_s, retry_s * 2.0);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_.connected = false;
}

}  // namespace lookout
