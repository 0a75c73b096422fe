#include "gui/live_recording.h"

#include <exception>
#include <filesystem>
#include <utility>

namespace lookout::gui {
namespace {

// Live cameras deliver H.264 already; intra-only H.264 writes several times faster than FFV1,
// so recording leaves the CPU to the cameras and the pipeline (as `lookout record` does).
constexpr const char* kLiveCodec = "h264";

// The rig's hull-point templates (hull_<name>_<side>.png beside it) belong with its
// calibration.yaml in a recording, or the recording cannot be processed with hull points.
void CopyHullTemplates(const std::string& rig_dir, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(rig_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("hull_", 0) == 0 && entry.path().extension() == ".png") {
      fs::copy_file(entry.path(), fs::path(dir) / name, fs::copy_options::skip_existing, error);
    }
  }
}

}  // namespace

LiveRecording::~LiveRecording() { Close(); }

void LiveRecording::SetRig(std::string source, std::string calibration_yaml, std::string rig_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  source_ = std::move(source);
  calibration_yaml_ = std::move(calibration_yaml);
  rig_dir_ = std::move(rig_dir);
}

void LiveRecording::Start(std::string dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  start_ = std::move(dir);
  stop_ = false;
}

void LiveRecording::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  start_.reset();
  stop_ = true;
}

void LiveRecording::Feed(const StereoFrame& frame, const std::function<double()>& fps) {
  std::optional<std::string> start;
  bool stop = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start.swap(start_);
    stop = std::exchange(stop_, false);
  }
  if (stop || start) EndRecorder();
  if (start) Open(*start, frame, fps());
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_) recorder_->Submit(frame);
}

void LiveRecording::Open(const std::string& dir, const StereoFrame& frame, double fps) {
  const cv::Mat& image = frame.left.empty() ? frame.right : frame.left;
  RecordingInfo info;
  std::string calibration_yaml, rig_dir;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    info.source = source_;
    calibration_yaml = calibration_yaml_;
    rig_dir = rig_dir_;
  }
  info.fps = fps;
  info.video_codec = kLiveCodec;
  info.width_px = image.cols;
  info.height_px = image.rows;
  std::unique_ptr<LiveRecorder> recorder;
  RecorderStatus failed;
  try {
    recorder = std::make_unique<LiveRecorder>(dir, info, calibration_yaml);
    CopyHullTemplates(rig_dir, dir);
  } catch (const std::exception& e) {
    failed.dir = dir;
    failed.stopped_because = "cannot record into " + dir + ": " + e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  recorder_ = std::move(recorder);
  if (!recorder_) last_ = failed;
}

void LiveRecording::EndRecorder() {
  std::unique_ptr<LiveRecorder> recorder;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!recorder_) return;
    recorder = std::move(recorder_);
    last_ = recorder->status();  // until the writer has finished
    last_->recording = false;
    closing_ = true;
  }
  if (closer_.joinable()) closer_.join();  // the recording before: long done
  closer_ = std::thread([this, recorder = std::move(recorder)] {
    recorder->Stop();
    const RecorderStatus final_status = recorder->status();
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = final_status;
    closing_ = false;
  });
}

void LiveRecording::Close() {
  EndRecorder();
  if (closer_.joinable()) closer_.join();
}

std::optional<RecorderStatus> LiveRecording::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_) return recorder_->status();
  return last_;
}

bool LiveRecording::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !recorder_ && !closing_;
}

}  // namespace lookout::gui
