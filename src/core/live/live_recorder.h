#pragma once

#include "core/io/recording.h"
#include "core/io/stereo_frame.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace lookout {

struct RecorderOptions {
  // Pairs waiting for the writer; when it falls further behind, new pairs are dropped (and
  // counted) rather than holding up the cameras. It is also what a kill can lose at most.
  double max_backlog_s = 1.0;
  // Below this much free space on the recording's disk the recording stops, cleanly closed.
  double min_free_mb = 200.0;
  // Free bytes on the disk holding `dir`; tests replace it. Default: std::filesystem::space.
  std::function<uint64_t(const std::string& dir)> free_bytes;
  void Check() const;
};

struct RecorderStatus {
  std::string dir;
  bool recording = false;  // false once stopped, by Stop() or by a failure
  int64_t frames_written = 0;
  int64_t frames_dropped = 0;   // the writer was more than max_backlog_s behind
  int64_t single_frames = 0;    // left out: one camera was lost (a recording holds pairs only)
  int64_t nav_dropped = 0;      // navigation lines left out: the writer was far behind
  int backlog = 0;              // pairs waiting to be written
  double elapsed_s = 0.0;       // recorded time, from the first pair
  uint64_t free_bytes = 0;      // on the recording's disk, at the last check
  std::string stopped_because;  // empty while recording and after Stop(); else the failure
};

// Records live pairs in the recording format (core/io/recording.h) on a writer thread of its
// own, so a slow disk never stalls capture or display (issue 8). Each pair is on disk (both
// videos and its frames.csv line, flushed) as soon as it is written, so a kill or a power
// loss leaves a playable recording of everything but the backlog. A full disk or a write
// error stops the recording with a message; what was written stays readable.
class LiveRecorder {
 public:
  // Creates the recording; throws lookout::Error naming the directory when it cannot.
  // `info.fps` is the nominal rate written to recording.yaml; times in frames.csv start at 0
  // with the first pair.
  LiveRecorder(const std::string& dir, const RecordingInfo& info,
               const std::string& calibration_yaml, RecorderOptions options = {});
  ~LiveRecorder();  // Stop()
  LiveRecorder(const LiveRecorder&) = delete;
  LiveRecorder& operator=(const LiveRecorder&) = delete;

  // Never blocks: queues a pair for the writer. False when it was not taken (stopped, backlog
  // full, or a single image while one camera is lost).
  bool Submit(const StereoFrame& frame);
  // Never blocks: queues a received navigation sentence for nav.nmea, its receive time on the
  // cameras' clock (steady seconds); it is written with its time from the first pair. False when
  // it was not taken (stopped, or kMaxNavBacklog lines waiting).
  bool SubmitNav(double receive_time_s, const std::string& sentence);
  // Writes what is queued, closes the files and joins the writer. Idempotent.
  void Stop();
  RecorderStatus status() const;

 private:
  void WriterMain();
  uint64_t FreeBytes() const;

  RecorderOptions options_;
  std::unique_ptr<RecordingWriter> writer_;  // used on the writer thread only
  int max_backlog_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
  double first_time_s_ = -1.0;
  double last_time_s_ = 0.0;
  std::deque<StereoFrame> queue_;
  static constexpr size_t kMaxNavBacklog = 100000;  // minutes of a busy AIS channel
  std::deque<std::pair<double, std::string>> nav_queue_;
  RecorderStatus status_;
  std::thread thread_;
};

// What a recording of live cameras is made of; StartLiveRecording builds the rest.
struct LiveRecordingSpec {
  std::string dir;
  std::string rig_path;        // empty: calibration.yaml says where the rig goes
  std::string codec = "h264";  // live cameras send H.264 already, and FFV1 is too slow at 1080p
  int h264_crf = 14;
  RecorderOptions recorder;
};

// Starts recording live cameras: recording.yaml names their specs ("live:LEFT | RIGHT"),
// `image_size` and `fps`; calibration.yaml is the rig file as it is, with its hull-point
// templates copied beside it, so the recording processes as the cameras did. Throws
// lookout::Error naming the directory or the rig file.
std::unique_ptr<LiveRecorder> StartLiveRecording(const LiveRecordingSpec& spec,
                                                 const std::string& left_spec,
                                                 const std::string& right_spec, cv::Size image_size,
                                                 double fps);

}  // namespace lookout
