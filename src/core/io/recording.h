#pragma once

#include "core/io/stereo_frame.h"

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

namespace lookout {

// What recording.yaml says about a recording.
struct RecordingInfo {
  std::string source = "unknown";  // e.g. "sim:resources/scenarios/demo.yaml", "rtsp://..."
  std::string created_utc;         // ISO 8601, filled in by the writer when empty
  double fps = 10.0;               // nominal frame rate
  int width_px = 0;
  int height_px = 0;
  // How the videos are coded. "ffv1": lossless (simulations, calibration). "utvideo":
  // lossless, about 5x faster to write than FFV1, files as large. "h264": intra-only x264
  // (ultrafast, 4:4:4, full range) at `h264_crf`, about 6x faster than FFV1 and 10x smaller:
  // what live cameras, already H.264, are recorded in.
  std::string video_codec = "ffv1";
  int h264_crf = 14;  // recording.yaml does not keep it
};

// Reads recording.yaml's text; throws lookout::Error naming `path` and the field.
RecordingInfo ParseRecordingInfo(const std::string& yaml_text, const std::string& path);

// A stereo recording is a directory (see docs/ARCHITECTURE.md, "Recording format"):
//   left.mkv, right.mkv   FFV1 (or UT Video, or intra-only H.264) in Matroska, every frame a
//                         keyframe, playable by ffmpeg and VLC
//   frames.csv            index,left_time_s,right_time_s (one line per pair, flushed per frame)
//   recording.yaml        format_version, source, created_utc, fps, width_px, height_px,
//                         video_codec
//   calibration.yaml      the rig calibration (core/geometry/rig_io.h)
//   truth.jsonl           optional, one JSON object per frame (simulator ground truth)
//   nav.nmea              optional, the navigation stream: "<time_s> <sentence>" per line
//                         (core/io/nav_log.h), receive times on the clock of frames.csv
//   scenario.yaml         optional, the scenario that produced it
namespace recording_files {
inline constexpr const char* kLeftVideo = "left.mkv";
inline constexpr const char* kRightVideo = "right.mkv";
inline constexpr const char* kFrames = "frames.csv";
inline constexpr const char* kInfo = "recording.yaml";
inline constexpr const char* kCalibration = "calibration.yaml";
inline constexpr const char* kTruth = "truth.jsonl";
inline constexpr const char* kNav = "nav.nmea";
inline constexpr const char* kScenario = "scenario.yaml";
}  // namespace recording_files

// Streams a recording to disk frame by frame. Everything written before a kill stays readable:
// each Write() flushes the frame to both videos (one Matroska cluster per frame), then its line
// to frames.csv. Nothing is fsync'ed, so a power loss can lose what the OS had not yet written.
class RecordingWriter {
 public:
  // Creates `dir` (and parents) and writes recording.yaml and calibration.yaml at once.
  // Throws lookout::Error naming the path when the directory or a file cannot be created.
  RecordingWriter(const std::string& dir, const RecordingInfo& info,
                  const std::string& calibration_yaml);
  ~RecordingWriter();  // closes the videos properly
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // Appends one pair; its images must match info's size. frame.index is ignored: the writer
  // numbers frames 0, 1, 2, ... Throws lookout::Error on a size mismatch or a write failure.
  void Write(const StereoFrame& frame);
  // Appends one line (no newline inside) to truth.jsonl, flushed.
  void AppendTruth(const std::string& json_line);
  // Appends one received NMEA sentence with its receive time (the clock of the frames' times)
  // to nav.nmea, flushed; the file is created by the first call. Throws lookout::Error for a
  // time that is not finite, a sentence holding a line end, or a write failure.
  void AppendNav(double time_s, const std::string& sentence);
  // Writes scenario.yaml.
  void WriteScenario(const std::string& scenario_yaml);
  // Closes the videos; further writes throw. Called by the destructor.
  void Close();

  int64_t frames_written() const { return frames_written_; }
  const std::string& dir() const { return dir_; }

 private:
  struct Impl;  // the two video encoders and the open text files
  std::string dir_;
  RecordingInfo info_;
  std::unique_ptr<Impl> impl_;
  int64_t frames_written_ = 0;
  bool closed_ = false;
};

// Reads a recording with sequential and frame-exact random access. Missing or cut frames.csv
// (a killed writer) is rebuilt from the videos, with times from index / fps.
class RecordingReader {
 public:
  // Throws lookout::Error naming the file: missing directory or video, unreadable video,
  // malformed recording.yaml, left and right frame counts that differ by more than one (one
  // unpaired last frame is a killed writer's: dropped, with a warning).
  explicit RecordingReader(const std::string& dir);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  const RecordingInfo& info() const;
  int64_t frame_count() const;
  const std::string& dir() const;
  // Paths inside the recording; HasTruth() and HasNav() tell whether truth.jsonl and nav.nmea
  // exist (ReadNavLog reads the latter).
  std::string CalibrationPath() const;
  std::string TruthPath() const;
  bool HasTruth() const;
  std::string NavPath() const;
  bool HasNav() const;
  // True when frames.csv was missing or cut and had to be rebuilt.
  bool IndexWasRebuilt() const;
  // What was repaired or worked around when opening (rebuilt index, a dropped unpaired last
  // frame, a video that was not closed properly); empty for a cleanly closed recording.
  const std::vector<std::string>& warnings() const;

  // Next frame in sequence; false at the end. Throws lookout::Error naming the video and the
  // frame when a frame fails to decode or is missing from the video.
  bool ReadNext(StereoFrame* frame);
  // Frame `index` exactly (0 <= index < frame_count()); the next ReadNext() continues after it.
  StereoFrame Read(int64_t index);
  // Makes the next ReadNext() return frame `index` (0 <= index <= frame_count(); frame_count()
  // means the end). Cheap: the videos are positioned on the next read.
  void Seek(int64_t index);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookout
