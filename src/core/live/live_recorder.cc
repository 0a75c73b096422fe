#include "core/live/live_recorder.h"

#include "core/geometry/rig_io.h"
#include "core/util/check.h"

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lookout {
namespace {

uint64_t FilesystemFreeBytes(const std::string& dir) {
  std::error_code error;
  const std::filesystem::space_info space = std::filesystem::space(dir, error);
  return error ? 0 : space.available;
}

std::string Megabytes(uint64_t bytes) {
  std::ostringstream text;
  text << (bytes >> 20) << " MB";
  return text.str();
}

std::string ReadRigFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  LOOKOUT_CHECK(file) << "cannot read the rig file " << path;
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

// The hull-point templates the rig names, relative to its folder, into the recording.
void CopyHullTemplates(const std::string& rig_path, const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path rig_dir = fs::path(rig_path).parent_path();
  for (const HullPoint& point : LoadRig(rig_path).hull_points) {
    for (const HullPoint::View* view : {&point.left, &point.right}) {
      if (!view->seen || view->template_file.empty()) continue;
      const fs::path to = fs::path(dir) / view->template_file;
      std::error_code error;
      fs::create_directories(to.parent_path(), error);
      fs::copy_file(rig_dir / view->template_file, to, fs::copy_options::overwrite_existing, error);
      LOOKOUT_CHECK(!error) << "cannot copy the hull-point template " << view->template_file
                            << " of " << rig_path << " into " << dir << ": " << error.message();
    }
  }
}

}  // namespace

std::unique_ptr<LiveRecorder> StartLiveRecording(const LiveRecordingSpec& spec,
                                                 const std::string& left_spec,
                                                 const std::string& right_spec, cv::Size image_size,
                                                 double fps) {
  RecordingInfo info;
  info.source = "live:" + left_spec + " | " + right_spec;
  info.fps = fps;
  info.width_px = image_size.width;
  info.height_px = image_size.height;
  info.video_codec = spec.codec;
  info.h264_crf = spec.h264_crf;
  const std::string calibration =
      spec.rig_path.empty()
          ? "# Recorded without a rig file. Calibrate the pair and write the rig here\n"
            "# (lookout calibrate ... -o " +
                spec.dir + "/calibration.yaml) to process it.\n"
          : ReadRigFile(spec.rig_path);
  auto recorder = std::make_unique<LiveRecorder>(spec.dir, info, calibration, spec.recorder);
  if (!spec.rig_path.empty()) CopyHullTemplates(spec.rig_path, spec.dir);
  return recorder;
}

void RecorderOptions::Check() const {
  LOOKOUT_CHECK(std::isfinite(max_backlog_s) && max_backlog_s > 0.0 && max_backlog_s <= 60.0)
      << "max_backlog_s must be in (0, 60], got " << max_backlog_s;
  LOOKOUT_CHECK(std::isfinite(min_free_mb) && min_free_mb >= 0.0)
      << "min_free_mb must be >= 0, got " << min_free_mb;
}

LiveRecorder::LiveRecorder(const std::string& dir, const RecordingInfo& info,
                           const std::string& calibration_yaml, RecorderOptions options)
    : options_(std::move(options)) {
  options_.Check();
  if (!options_.free_bytes) options_.free_bytes = FilesystemFreeBytes;
  writer_ = std::make_unique<RecordingWriter>(dir, info, calibration_yaml);
  max_backlog_ = std::max(2, static_cast<int>(std::ceil(options_.max_backlog_s * info.fps)));
  status_.dir = dir;
  status_.recording = true;
  status_.free_bytes = FreeBytes();
  thread_ = std::thread([this] { WriterMain(); });
}

LiveRecorder::~LiveRecorder() { Stop(); }

uint64_t LiveRecorder::FreeBytes() const { return options_.free_bytes(status_.dir); }

bool LiveRecorder::Submit(const StereoFrame& frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!status_.recording || stop_) return false;
  if (frame.left.empty() || frame.right.empty()) {
    ++status_.single_frames;
    return false;
  }
  if (static_cast<int>(queue_.size()) >= max_backlog_) {
    ++status_.frames_dropped;
    return false;
  }
  if (first_time_s_ < 0.0) first_time_s_ = frame.left_time_s;
  // Times from the first pair; the images are shared, not copied (cameras hand over new Mats).
  StereoFrame queued = frame;
  queued.left_time_s -= first_time_s_;
  queued.right_time_s -= first_time_s_;
  queue_.push_back(std::move(queued));
  changed_.notify_all();
  return true;
}

bool LiveRecorder::SubmitNav(double receive_time_s, const std::string& sentence) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!status_.recording || stop_) return false;
  if (nav_queue_.size() >= kMaxNavBacklog) {
    ++status_.nav_dropped;
    return false;
  }
  nav_queue_.emplace_back(receive_time_s, sentence);
  changed_.notify_all();
  return true;
}

void LiveRecorder::WriterMain() {
  const uint64_t min_free = static_cast<uint64_t>(options_.min_free_mb * 1024.0 * 1024.0);
  double next_space_check_s = 0.0;
  std::string failure;
  while (true) {
    StereoFrame frame;
    bool have_frame = false;
    std::deque<std::pair<double, std::string>> nav;
    double zero_s = 0.0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // Navigation lines wait for the first pair: their times count from it.
      const auto nav_ready = [this] { return !nav_queue_.empty() && first_time_s_ >= 0.0; };
      changed_.wait(lock, [&] { return stop_ || !queue_.empty() || nav_ready(); });
      if (nav_ready()) {
        nav.swap(nav_queue_);
        zero_s = first_time_s_;
      }
      if (!queue_.empty()) {
        frame = std::move(queue_.front());
        queue_.pop_front();
        have_frame = true;
      } else if (nav.empty()) {
        break;  // stop_ and everything written
      }
    }
    try {
      for (const auto& [time_s, sentence] : nav) writer_->AppendNav(time_s - zero_s, sentence);
    } catch (const std::exception& e) {
      failure = e.what();
      break;
    }
    if (!have_frame) continue;
    // The space is checked once a second of recorded time, and before the first frame.
    if (frame.left_time_s >= next_space_check_s) {
      const uint64_t free = FreeBytes();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        status_.free_bytes = free;
      }
      next_space_check_s = frame.left_time_s + 1.0;
      if (free < min_free) {
        failure = "the disk holding " + status_.dir + " is nearly full (" + Megabytes(free) +
                  " free, the recording stops below " + Megabytes(min_free) + ")";
        break;
      }
    }
    try {
      writer_->Write(frame);
    } catch (const std::exception& e) {
      failure = e.what();
      if (errno == ENOSPC) failure += " (the disk is full)";
      break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++status_.frames_written;
    last_time_s_ = frame.left_time_s;
  }
  std::string close_failure;
  try {
    writer_->Close();
  } catch (const std::exception& e) {
    close_failure = e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_.recording = false;
  if (!failure.empty()) {
    std::ostringstream text;
    text << "recording stopped after " << status_.frames_written << " frames: " << failure
         << "; what was written stays readable";
    status_.stopped_because = text.str();
  } else if (!close_failure.empty()) {
    status_.stopped_because = close_failure;
  }
  queue_.clear();
  nav_queue_.clear();
}

void LiveRecorder::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

RecorderStatus LiveRecorder::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  RecorderStatus status = status_;
  status.backlog = static_cast<int>(queue_.size());
  status.elapsed_s = status.frames_written > 0 ? last_time_s_ : 0.0;
  return status;
}

}  // namespace lookout
