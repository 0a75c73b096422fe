#pragma once

#include "core/io/stereo_frame.h"
#include "core/live/live_recorder.h"

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace lookout::gui {

// The optional recording of a live session (issue 8). Started and stopped by request from the
// GUI thread; created, fed and closed on the source thread, so the GUI thread never opens,
// writes or closes a file. Plain C++: no Qt.
class LiveRecording {
 public:
  LiveRecording() = default;
  ~LiveRecording();  // Close()
  LiveRecording(const LiveRecording&) = delete;
  LiveRecording& operator=(const LiveRecording&) = delete;

  // Source thread, before the first Feed(): the camera specs and the rig file every
  // recording is made of (core StartLiveRecording).
  void SetRig(std::string left_spec, std::string right_spec, std::string rig_path);
  // Any thread: recording into `dir` starts with the next frame (ending one in progress).
  void Start(std::string dir);
  // Any thread: the recording ends with the next frame.
  void Stop();

  // Source thread: applies what was asked, then submits `frame` while recording (never
  // blocks). `fps` gives the nominal rate, asked when a recording starts.
  void Feed(const StereoFrame& frame, const std::function<double()>& fps);
  // Any thread (the navigation inputs'): a received navigation sentence into the recording's
  // nav.nmea while recording (never blocks); dropped when none runs.
  void SubmitNav(double receive_time_s, const std::string& sentence);
  // Source thread, at the end: stops the recorder and waits for its writer.
  void Close();

  // Any thread, short locks only: the recording in progress, or the last one (then
  // `recording` is false); nullopt before the first. A recording that could not be created
  // reads recording == false with the reason in stopped_because.
  std::optional<RecorderStatus> status() const;
  // Any thread: no recorder has files open (none started, or the last one is closed).
  bool closed() const;

 private:
  void Open(const std::string& dir, const StereoFrame& frame, double fps);
  // Hands the recorder to closer_, which flushes and closes it: the cameras are not held up.
  void EndRecorder();

  mutable std::mutex mutex_;
  std::string left_spec_, right_spec_, rig_path_;
  std::optional<std::string> start_;  // the folder asked for, not applied yet
  bool stop_ = false;
  std::unique_ptr<LiveRecorder> recorder_;  // replaced on the source thread only
  std::optional<RecorderStatus> last_;      // of the recording that ended
  bool closing_ = false;                    // closer_ is still writing what was queued
  std::thread closer_;                      // source thread only
};

}  // namespace lookout::gui
