#pragma once

#include "core/live/frame_grabber.h"
#include "core/live/timed_image.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace lookout {

enum class CameraState { kConnecting, kStreaming, kLost, kStopped };
const char* CameraStateName(CameraState state);  // "connecting", "streaming", ...

// What a camera's thread reports; a copy, safe to read on any thread.
struct CameraStatus {
  std::string name;  // "left" / "right"
  std::string spec;  // as the user wrote it
  CameraState state = CameraState::kConnecting;
  double since_s = 0.0;        // live-clock time of the last change of state
  double last_frame_s = -1.0;  // live-clock time of the newest image, -1 before the first
  double retry_in_s = 0.0;     // when lost: seconds until the next attempt to reopen
  std::string error;           // why it was lost (or the last failed open)
  int64_t frames = 0;          // images delivered since the start
  int64_t reconnects = 0;      // successful reopenings after a loss
  double fps = 0.0;            // measured over the last two seconds
};

struct ReconnectOptions {
  double first_retry_s = 0.5;  // back-off after a loss, doubled after each failed attempt
  double max_retry_s = 8.0;
  void Check() const;
};

// Reads one camera on a thread of its own (issue 8): each image is stamped with its capture
// time on the live clock (the grabber's, else its arrival) and handed to `sink` (on this
// thread). A stream that fails, ends or
// does not open is reopened with back-off until Stop(); nothing here ever throws to the
// caller, the status says what is wrong.
class CameraStream {
 public:
  using Clock = std::chrono::steady_clock;
  // Opens the camera; throws lookout::Error with a message naming it when it cannot.
  using Opener = std::function<std::unique_ptr<FrameGrabber>()>;
  using Sink = std::function<void(TimedImage&& image)>;

  CameraStream(std::string name, std::string spec, Opener opener, Sink sink,
               ReconnectOptions reconnect, Clock::time_point epoch);
  ~CameraStream();  // Stop() and join
  CameraStream(const CameraStream&) = delete;
  CameraStream& operator=(const CameraStream&) = delete;

  // Asks the thread to end and waits for it: at most one blocked read (a stalled stream
  // ends within GrabberOptions::stall_timeout_s).
  void Stop();
  CameraStatus status() const;
  CameraState state() const;

 private:
  void Run();
  void SetState(CameraState state, const std::string& error = {});
  double Now() const;
  // Sleeps up to `seconds`; false when Stop() came first.
  bool WaitRetry(double seconds);

  Opener opener_;
  Sink sink_;
  ReconnectOptions reconnect_;
  Clock::time_point epoch_;

  mutable std::mutex mutex_;
  std::condition_variable stop_changed_;
  bool stop_ = false;
  CameraStatus status_;
  double retry_at_s_ = 0.0;
  std::deque<double> recent_frames_;  // times of the last two seconds' images
  std::thread thread_;
};

}  // namespace lookout
