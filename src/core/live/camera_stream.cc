#include "core/live/camera_stream.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>

namespace lookout {

const char* CameraStateName(CameraState state) {
  switch (state) {
    case CameraState::kConnecting:
      return "connecting";
    case CameraState::kStreaming:
      return "streaming";
    case CameraState::kLost:
      return "lost";
    case CameraState::kStopped:
      return "stopped";
  }
  return "unknown";
}

void ReconnectOptions::Check() const {
  LOOKOUT_CHECK(std::isfinite(first_retry_s) && first_retry_s >= 0.01 && first_retry_s <= 60.0)
      << "first_retry_s must be in [0.01, 60], got " << first_retry_s;
  LOOKOUT_CHECK(std::isfinite(max_retry_s) && max_retry_s >= first_retry_s && max_retry_s <= 600.0)
      << "max_retry_s must be in [first_retry_s, 600], got " << max_retry_s;
}

CameraStream::CameraStream(std::string name, std::string spec, Opener opener, Sink sink,
                           ReconnectOptions reconnect, Clock::time_point epoch)
    : opener_(std::move(opener)), sink_(std::move(sink)), reconnect_(reconnect), epoch_(epoch) {
  reconnect_.Check();
  status_.name = std::move(name);
  status_.spec = std::move(spec);
  status_.since_s = Now();
  thread_ = std::thread([this] { Run(); });
}

CameraStream::~CameraStream() { Stop(); }

void CameraStream::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

double CameraStream::Now() const {
  return std::chrono::duration<double>(Clock::now() - epoch_).count();
}

CameraState CameraStream::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.state;
}

CameraStatus CameraStream::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  CameraStatus status = status_;
  const double now = Now();
  status.retry_in_s = status.state == CameraState::kLost ? std::max(0.0, retry_at_s_ - now) : 0.0;
  const auto recent = std::count_if(recent_frames_.begin(), recent_frames_.end(),
                                    [&](double t) { return t > now - 2.0; });
  status.fps = static_cast<double>(recent) / 2.0;
  return status;
}

void CameraStream::SetState(CameraState state, const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state != state) status_.since_s = Now();
  status_.state = state;
  if (!error.empty()) status_.error = error;
}

bool CameraStream::WaitRetry(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  retry_at_s_ = Now() + seconds;
  return !stop_changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                                 [this] { return stop_; });
}

void CameraStream::Run() {
  double retry_s = reconnect_.first_retry_s;
  bool ever_streamed = false;
  std::string lost_because;  // why the stream was lost, until it streams again
  const auto stopping = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    return stop_;
  };
  while (!stopping()) {
    std::unique_ptr<FrameGrabber> grabber;
    try {
      grabber = opener_();
    } catch (const std::exception& e) {
      // After a loss, why it was lost stays first: the failed reopening comes second.
      SetState(CameraState::kLost, lost_because.empty()
                                       ? std::string(e.what())
                                       : lost_because + "; reopening: " + e.what());
      if (!WaitRetry(retry_s)) break;
      retry_s = std::min(2.0 * retry_s, reconnect_.max_retry_s);
      continue;
    }
    bool first = true;
    cv::Mat image;
    while (!stopping() && grabber->Grab(&image)) {
      const auto captured = grabber->CaptureTime();
      const double now =
          captured ? std::chrono::duration<double>(*captured - epoch_).count() : Now();
      if (first) {
        SetState(CameraState::kStreaming);
        std::lock_guard<std::mutex> lock(mutex_);
        if (ever_streamed) ++status_.reconnects;
        ever_streamed = true;
        first = false;
        lost_because.clear();
        retry_s = reconnect_.first_retry_s;
      }
      TimedImage timed;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        timed.sequence = status_.frames++;
        status_.last_frame_s = now;
        recent_frames_.push_back(now);
        while (!recent_frames_.empty() && recent_frames_.front() < now - 2.0)
          recent_frames_.pop_front();
      }
      timed.time_s = now;
      timed.image = std::move(image);
      image = cv::Mat();
      sink_(std::move(timed));
    }
    const std::string why = grabber->LastError();
    grabber.reset();
    if (stopping()) break;
    lost_because = !why.empty() ? why
                   : first      ? "opened, but no image came"
                                : "the stream stopped or stalled";
    SetState(CameraState::kLost, lost_because);
    if (!WaitRetry(retry_s)) break;
    retry_s = std::min(2.0 * retry_s, reconnect_.max_retry_s);
  }
  SetState(CameraState::kStopped);
}

}  // namespace lookout
