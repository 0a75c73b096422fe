#include "core/live/frame_grabber.h"

#include "core/live/gst_grabber.h"
#include "core/util/check.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace lookout {
namespace {

// Every pipeline ends in BGR at an appsink that keeps only the newest image: a slow reader
// gets fresh frames, not a growing backlog.
using Clock = std::chrono::steady_clock;

constexpr const char* kAppSinkTail =
    " ! videoconvert ! video/x-raw,format=BGR ! appsink sync=false max-buffers=1 drop=true";

class CaptureGrabber : public FrameGrabber {
 public:
  explicit CaptureGrabber(cv::VideoCapture capture) : capture_(std::move(capture)) {}

  bool Grab(cv::Mat* bgr) override {
    if (!capture_.read(*bgr) || bgr->empty()) return false;
    if (bgr->type() == CV_8UC1) cv::cvtColor(*bgr, *bgr, cv::COLOR_GRAY2BGR);
    return bgr->type() == CV_8UC3;
  }

 protected:
  cv::VideoCapture capture_;
};

// A video file as a camera: each frame delivered when it is due on the file clock
// (GrabberOptions::file_epoch); frames already past are skipped.
class FileGrabber : public CaptureGrabber {
 public:
  FileGrabber(cv::VideoCapture capture, Clock::time_point epoch)
      : CaptureGrabber(std::move(capture)), epoch_(epoch) {
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0.0 && fps_ < 1000.0)) fps_ = 10.0;
    const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    frame_count_ = count >= 1.0 && count < 1e9 ? static_cast<int64_t>(count) : 0;
    next_ = DueNow();
    SeekTo(next_);
  }

  bool Grab(cv::Mat* bgr) override {
    while (true) {
      // Behind (slow decoding): skip to the frame that is due. grab() without retrieve()
      // spares the conversion; seeking would be slower (OpenCV's frame-exact seek decodes
      // forward from an earlier position).
      while (DueNow() > next_) {
        if (!capture_.grab() && !Rewind()) return false;
        ++next_;
      }
      if (!CaptureGrabber::Grab(bgr) && !(Rewind() && CaptureGrabber::Grab(bgr))) return false;
      const Clock::time_point due = DueTime(next_++);
      // Delivered more than half a frame late it would pair with the other file's next frame.
      if (Clock::now() > due + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(0.5 / fps_))) {
        continue;
      }
      std::this_thread::sleep_until(due);
      return true;
    }
  }

 private:
  Clock::time_point DueTime(int64_t index) const {
    return epoch_ +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(index / fps_));
  }
  int64_t DueNow() const {
    return static_cast<int64_t>(
        std::floor(std::chrono::duration<double>(Clock::now() - epoch_).count() * fps_));
  }
  // At the end of the file: it starts over, as a camera that goes on (the file loops).
  bool Rewind() {
    if (frame_count_ <= 0 || !capture_.set(cv::CAP_PROP_POS_FRAMES, 0.0)) return false;
    next_ = (next_ / frame_count_ + (next_ % frame_count_ != 0 ? 1 : 0)) * frame_count_;
    return true;
  }
  void SeekTo(int64_t index) {
    next_ = index;
    const int64_t in_file = frame_count_ > 0 ? index % frame_count_ : index;
    if (in_file > 0) capture_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(in_file));
  }

  Clock::time_point epoch_;
  double fps_ = 10.0;
  int64_t frame_count_ = 0;  // 0: unknown (the file does not say)
  int64_t next_ = 0;         // on the file clock; the file loops every frame_count_ frames
};

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

cv::VideoCapture OpenV4l2(const SourceSpec& spec) {
  std::error_code error;
  LOOKOUT_CHECK(std::filesystem::exists(spec.target, error))
      << "camera '" << spec.text << "': no such device " << spec.target
      << " (is the camera plugged in? `ls /dev/video*` lists the ones there are)";
  cv::VideoCapture capture(spec.target, cv::CAP_V4L2);
  LOOKOUT_CHECK(capture.isOpened()) << "camera '" << spec.text << "': " << spec.target
                                    << " exists but does not open as a V4L2 capture device "
                                       "(in use by another program, or no permission?)";
  const auto set = [&](const char* key, int property) {
    const auto it = spec.params.find(key);
    if (it != spec.params.end()) capture.set(property, std::stod(it->second));
  };
  set("width", cv::CAP_PROP_FRAME_WIDTH);
  set("height", cv::CAP_PROP_FRAME_HEIGHT);
  set("fps", cv::CAP_PROP_FPS);
  return capture;
}

}  // namespace

void GrabberOptions::Check() const {
  LOOKOUT_CHECK(std::isfinite(rtsp_latency_ms) && rtsp_latency_ms >= 0.0 &&
                rtsp_latency_ms <= 5000.0)
      << "rtsp_latency_ms must be in [0, 5000], got " << rtsp_latency_ms;
  LOOKOUT_CHECK(std::isfinite(stall_timeout_s) && stall_timeout_s >= 0.2 && stall_timeout_s <= 60.0)
      << "stall_timeout_s must be in [0.2, 60], got " << stall_timeout_s;
  LOOKOUT_CHECK(std::isfinite(open_timeout_s) && open_timeout_s >= 0.2 && open_timeout_s <= 120.0)
      << "open_timeout_s must be in [0.2, 120], got " << open_timeout_s;
}

std::string RtspPipeline(const std::string& url, const GrabberOptions& options) {
  const long timeout_us = std::lround(options.stall_timeout_s * 1e6);
  std::ostringstream pipeline;
  pipeline << "rtspsrc location=" << Quoted(url)
           << " latency=" << std::lround(options.rtsp_latency_ms)
           << " protocols=" << (options.rtsp_over_tcp ? "tcp" : "udp") << " timeout=" << timeout_us
           << " tcp-timeout=" << timeout_us << " ! decodebin" << kAppSinkTail;
  return pipeline.str();
}

std::unique_ptr<FrameGrabber> OpenGrabber(const SourceSpec& spec, const GrabberOptions& options) {
  options.Check();
  cv::VideoCapture capture;
  switch (spec.kind) {
    case SourceKind::kV4l2:
      capture = OpenV4l2(spec);
      break;
    case SourceKind::kRtsp:
      return OpenGstGrabber(RtspPipeline(spec.target, options), spec.text, options);
    case SourceKind::kGstreamer: {
      std::string pipeline = spec.target;
      if (pipeline.find("appsink") == std::string::npos) pipeline += kAppSinkTail;
      return OpenGstGrabber(pipeline, spec.text, options);
    }
    case SourceKind::kFile: {
      std::error_code error;
      LOOKOUT_CHECK(std::filesystem::is_regular_file(spec.target, error))
          << "camera '" << spec.text << "': no such file " << spec.target;
      capture.open(spec.target, cv::CAP_FFMPEG);
      LOOKOUT_CHECK(capture.isOpened())
          << "camera '" << spec.text << "': " << spec.target << " does not open as a video";
      const Clock::time_point epoch =
          options.file_epoch == Clock::time_point{} ? Clock::now() : options.file_epoch;
      return std::make_unique<FileGrabber>(std::move(capture), epoch);
    }
    case SourceKind::kFfmpeg:
      capture.open(
          spec.target, cv::CAP_FFMPEG,
          {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, static_cast<int>(options.stall_timeout_s * 1000),
           cv::CAP_PROP_READ_TIMEOUT_MSEC, static_cast<int>(options.stall_timeout_s * 1000)});
      LOOKOUT_CHECK(capture.isOpened())
          << "camera '" << spec.text << "': FFmpeg cannot open the stream";
      break;
  }
  return std::make_unique<CaptureGrabber>(std::move(capture));
}

}  // namespace lookout
