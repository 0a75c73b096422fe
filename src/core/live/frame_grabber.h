#pragma once

#include "core/live/source_spec.h"

#include <memory>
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
};

struct GrabberOptions {
  double rtsp_latency_ms = 100.0;   // rtspsrc jitter buffer: higher rides out network jitter
  bool rtsp_over_tcp = true;        // interleaved RTP over the RTSP connection: no lost packets
  double stall_timeout_s = 3.0;     // no data this long: the stream counts as failed
  void Check() const;
};

// Opens `spec` with OpenCV (GStreamer for rtsp:// and gst:, V4L2, FFmpeg for files and other
// URLs). Throws lookout::Error naming the spec and what is wrong: a device that does not
// exist or cannot be opened, a stream that does not answer, a file that is not a video.
std::unique_ptr<FrameGrabber> OpenGrabber(const SourceSpec& spec, const GrabberOptions& options);

// The GStreamer pipeline OpenGrabber uses for an rtsp:// spec (exposed for messages and tests).
std::string RtspPipeline(const std::string& url, const GrabberOptions& options);

}  // namespace lookout
