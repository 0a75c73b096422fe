#pragma once

#include "core/live/frame_grabber.h"

#include <memory>
#include <string>

namespace lookout {

// A camera read from a GStreamer pipeline that ends in an appsink delivering BGR (issue 8).
// Unlike OpenCV's GStreamer capture, which waits on the appsink for ever and never reads the
// bus, this one gives up after `stall_timeout_s` without an image and ends on the pipeline's
// errors and end-of-stream, with GStreamer's own message in LastError(): a camera that goes
// silent is reopened in seconds, not never.
// Throws lookout::Error naming `spec_text` when the pipeline does not parse, does not start or
// yields no image within `open_timeout_s` (the error GStreamer gave, e.g. "Not Found").
std::unique_ptr<FrameGrabber> OpenGstGrabber(const std::string& pipeline,
                                             const std::string& spec_text,
                                             const GrabberOptions& options);

}  // namespace lookout
