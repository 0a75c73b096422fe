#include "gui/live_recording.h"

#include <exception>
#include <utility>

namespace lookout::gui {
LiveRecording::~LiveRecording() { Close(); }

void LiveRecording::SetRig(std::string left_spec, std::string right_spec, std::string rig_path) {
  std::lock_guard<std::mutex> lock(mutex_);
  left_spec_ = std::move(left_spec);
  right_spec_ = std::move(right_spec);
  rig_path_ = std::move(rig_path);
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
  LiveRecordingSpec spec;
  spec.dir = dir;
  std::string left_spec, right_spec;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    spec.rig_path = rig_path_;
    left_spec = left_spec_;
    right_spec = right_spec_;
  }
  std::unique_ptr<LiveRecorder> recorder;
  RecorderStatus failed;
  try {
    recorder = StartLiveRecording(spec, left_spec, right_spec, image.size(), fps);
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

void LiveRecording::SubmitNav(double receive_time_s, const std::string& sentence) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_) recorder_->SubmitNav(receive_time_s, sentence);
}

}  // namespace lookout::gui
