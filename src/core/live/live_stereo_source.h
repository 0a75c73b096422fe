#pragma once

#include "core/io/frame_source.h"
#include "core/live/camera_stream.h"
#include "core/live/stereo_pairer.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

namespace lookout {

struct LiveOptions {
  std::string left;  // source specs (core/live/source_spec.h)
  std::string right;
  // Pairing tolerance; 0: half the measured frame period (issue 8's default).
  double pair_tolerance_s = 0.0;
  // Known extra delay of the right stream (a longer cable, a slower encoder): subtracted from
  // its arrival times before pairing.
  double right_delay_s = 0.0;
  // A camera that lost its stream, or has not delivered for this long, is lost: the other
  // one's images go on alone.
  double lost_after_s = 1.0;
  GrabberOptions grabber;
  ReconnectOptions reconnect;
  void Check() const;
};

// Both cameras and how they pair, for status bars and the connect dialog.
struct LiveStatus {
  CameraStatus cameras[2];  // by Side
  PairingStats pairing;
  int64_t single_frames = 0;  // delivered with one side empty while the other camera was lost
  int64_t dropped = 0;        // pairs replaced before Next() took them (a slow consumer)
};

// Live stereo input behind FrameSource (issue 8): each camera on its own thread
// (CameraStream), images paired by capture time (StereoPairer). While one camera is lost the
// other's images are delivered alone, the lost side's Mat empty, so the display keeps moving;
// the lost camera is reopened with back-off meanwhile.
class LiveStereoSource : public FrameSource {
 public:
  // Starts both cameras at once; throws lookout::Error only for bad options or a spec that
  // does not parse. A camera that does not open is retried and shows in status().
  explicit LiveStereoSource(const LiveOptions& options);
  // Tests: cameras from other openers (fakes), same pairing and reconnection.
  LiveStereoSource(const LiveOptions& options, CameraStream::Opener left,
                   CameraStream::Opener right);
  ~LiveStereoSource() override;

  // Waits for the next pair (or a single image while the other camera is lost); false once
  // Stop() was called. Frames are numbered 0, 1, 2 ...; times are on the live clock.
  bool Next(StereoFrame* frame) override;
  // Like Next() but gives up after `timeout`; false on timeout or stop.
  bool NextFor(StereoFrame* frame, std::chrono::milliseconds timeout);
  std::string Describe() const override;

  // Ends both camera threads and wakes Next(). Idempotent.
  void Stop();
  LiveStatus status() const;
  // Seconds on the live clock that frame and status times are given on.
  double NowS() const;
  const LiveOptions& options() const { return options_; }

 private:
  void OnImage(Side side, TimedImage&& image);
  void Emit(StereoFrame&& frame);

  LiveOptions options_;
  CameraStream::Clock::time_point epoch_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  bool stopped_ = false;
  StereoPairer pairer_;
  std::deque<StereoFrame> ready_frames_;
  double last_image_s_[2] = {-1.0, -1.0};
  int64_t next_index_ = 0;
  int64_t single_frames_ = 0;
  int64_t dropped_ = 0;
  std::unique_ptr<CameraStream> cameras_[2];
  // The same, for the camera threads: set once both exist (a camera may deliver before).
  std::atomic<const CameraStream*> running_[2] = {nullptr, nullptr};
};

}  // namespace lookout
