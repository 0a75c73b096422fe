#pragma once

#include "core/live/source_spec.h"

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace lookout {

// One open camera: blocking reads of BGR images. Implementations are not thread-safe; a
// CameraStream owns one and calls it from its own thread only.
class FrameGrabber {
 public:
  virtual ~FrameGrabber() = default;
  // Waits for the next image; false when the stream ended or failed (the caller reopens).
  virtual bool Grab(cv::Mat* bgr) = 0;
  // Why the last Grab() failed, when the grabber knows; empty otherwise.
  virtual std::string LastError() const { return {}; }
  // When the last grabbed image was captured, when the source says (GStreamer's timestamps:
  // for RTSP the jitter buffer's, from the packets' arrival and the sender's clock, before
  // decoding); nullopt: the caller stamps the image as it comes out of Grab().
  virtual std::optional<std::chrono::steady_clock::time_point> CaptureTime() const {
    return std::nullopt;
  }
};

struct GrabberOptions {
  double rtsp_latency_ms = 100.0;  // rtspsrc jitter buffer: higher rides out network jitter
  bool rtsp_over_tcp = true;       // interleaved RTP over the RTSP connection: no lost packets
  double stall_timeout_s = 3.0;    // no image this long: the stream counts as failed
  double open_timeout_s = 10.0;    // connecting, up to the first image
  // A file: camera plays as if it had been recording since this instant: frame k is due at
  // epoch + k / fps, from wherever the file is opened (or reopened at its end: it loops), so
  // two files of one recording stay in step as two real cameras would. Default: at opening.
  std::chrono::steady_clock::time_point file_epoch{};
  void Check() const;
};

// Opens `spec`: rtsp:// and gst: through GStreamer's appsink (gst_grabber.h), V4L2 and
// FFmpeg (files, other URLs) through OpenCV. Throws lookout::Error naming the spec and what is
// wrong: a device that does not exist or cannot be opened, a stream that does not answer, a file
// that is not a video.
std::unique_ptr<FrameGrabber> OpenGrabber(const SourceSpec& spec, const GrabberOptions& options);

// The GStreamer pipeline OpenGrabber uses for an rtsp:// spec (exposed for messages and tests).
std::string RtspPipeline(const std::string& url, const GrabberOptions& options);

}  // namespace lookout
