#pragma once

#include <map>
#include <string>

namespace lookout {

// How a camera is reached. Specs are URL-like, written in rig or session files and on the
// command line:
//   v4l2:///dev/video0[?width=1920&height=1080&fps=10]   a USB (V4L2) camera
//   rtsp://host[:port]/path                              an IP camera (GStreamer rtspsrc)
//   gst:PIPELINE                                         a live GStreamer pipeline (appsink added;
//                                                        it keeps the newest image only)
//   file:PATH                                            a video file, read at its frame rate
//   ffmpeg:URL, http://..., udp://..., rtmp://...        anything OpenCV's FFmpeg opens
enum class SourceKind { kV4l2, kRtsp, kGstreamer, kFile, kFfmpeg };

struct SourceSpec {
  SourceKind kind = SourceKind::kFile;
  std::string text;                           // as the user wrote it
  std::string target;                         // device path, URL, pipeline or file path
  std::map<std::string, std::string> params;  // v4l2 query parameters
};

// Throws lookout::Error naming the spec when it is empty or its scheme is unknown.
SourceSpec ParseSourceSpec(const std::string& text);
const char* SourceKindName(SourceKind kind);

}  // namespace lookout
