#pragma once

#include "core/io/frame_source.h"
#include "core/io/stereo_frame.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace lookout {

// One frame as it leaves the playback thread.
struct PlaybackFrame {
  StereoFrame frame;
  // Not the successor of the frame delivered before (first frame, seek, step back, loop):
  // whoever keeps state across frames (the tracker) starts over.
  bool restart = false;
  std::chrono::steady_clock::time_point read_at;  // when it left the source, for latency
};

// What the playback thread reports, called on that thread (keep them short and thread-safe).
struct PlaybackEvents {
  std::function<void(bool playing)> playing_changed;
  std::function<void()> end_reached;
  // A frame that does not decode or a failed seek; playback pauses and stays usable.
  std::function<void(const std::string& message)> error;
};

// Playback of a seekable FrameSource on a thread of its own (GUIDE §3: pacing, rate, loop,
// step and seek live in the source). Run() delivers frames until Stop(); the controls are
// thread-safe and take effect between frames. Paced playback advances a media clock by
// wall-clock time times the rate (PlotJuggler's playback loop) and delivers each frame when
// the clock reaches its capture time; unpaced playback delivers as fast as `deliver` returns.
class PacedPlayback {
 public:
  // Hands a frame on; false when the receiver is gone (Run() then returns). May block, e.g.
  // until the consumer has taken the previous frame.
  using FrameSink = std::function<bool(PlaybackFrame&&)>;

  static constexpr double kMinRate = 0.25;
  static constexpr double kMaxRate = 8.0;

  PacedPlayback(std::unique_ptr<FrameSource> source, PlaybackEvents events);
  ~PacedPlayback();

  // Delivers the first frame, then follows the controls until Stop() or a failed delivery.
  void Run(const FrameSink& deliver);

  void Play();  // at the end: starts over from the first frame
  void Pause();
  // Moves `delta` frames (+1: the next one) and pauses.
  void Step(int delta);
  // Shows frame `index` (clamped into the recording); calls in quick succession collapse
  // into the newest (slider drags).
  void Seek(int64_t index);
  void SetRate(double rate);  // clamped to [kMinRate, kMaxRate]
  void SetLoop(bool loop);
  void SetPaced(bool paced);
  // Pauses right after delivering frame `index` (-1: never); for screenshots and tests.
  void PauseAfter(int64_t index);
  void Stop();

  int64_t FrameCount() const { return frame_count_; }
  FrameSource& source() { return *source_; }

 private:
  using Clock = std::chrono::steady_clock;
  // Reads and delivers; false when the receiver is gone. Errors pause and are reported.
  bool ReadAndDeliver(std::optional<int64_t> seek_to, bool restart);
  bool Deliver(PlaybackFrame&& frame);
  // Wall-clock time at which the frame captured at `time_s` is due.
  Clock::time_point DueTime(double time_s) const;
  void Reanchor(double media_time_s);  // call with mutex_ held
  void ReportPlaying();                // call without mutex_ held

  std::unique_ptr<FrameSource> source_;
  PlaybackEvents events_;
  const FrameSink* deliver_ = nullptr;
  int64_t frame_count_ = 0;

  // Controls, written by any thread under mutex_; woken through changed_.
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
  bool playing_ = false;
  bool reported_playing_ = false;  // what playing_changed last said (playback thread only)
  bool loop_ = false;
  bool paced_ = true;
  double rate_ = 1.0;
  int64_t seek_ = -1;
  int step_ = 0;
  int64_t pause_after_ = -1;
  bool reanchor_ = true;  // the media clock restarts at the next frame

  // Written by the playback thread under mutex_.
  int64_t current_index_ = -1;  // last frame delivered, and its capture time
  double current_time_s_ = 0.0;
  std::optional<PlaybackFrame> pending_;  // read ahead, waiting for its time
  Clock::time_point anchor_wall_;
  double anchor_media_s_ = 0.0;
};

}  // namespace lookout
