#include "core/live/source_spec.h"

#include "core/util/check.h"
#include "core/util/number_text.h"
#include "core/util/untrusted_text.h"

#include <sstream>

namespace lookout {
namespace {

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// "width=1920&height=1080" -> {width: 1920, height: 1080}.
std::map<std::string, std::string> ParseQuery(const std::string& spec, const std::string& query) {
  std::map<std::string, std::string> params;
  std::istringstream items(query);
  std::string item;
  while (std::getline(items, item, '&')) {
    const size_t eq = item.find('=');
    LOOKOUT_CHECK(eq != std::string::npos && eq > 0)
        << "camera '" << spec << "': '" << item << "' is not key=value";
    params[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return params;
}

}  // namespace

SourceSpec ParseSourceSpec(const std::string& text) {
  LOOKOUT_CHECK(!text.empty()) << "camera source is empty; expected e.g. rtsp://host/stream, "
                                  "v4l2:///dev/video0, gst:PIPELINE or file:PATH";
  // Found by fuzzing (tests/fuzz): a NUL made the message empty, and a spec reaches GStreamer.
  const size_t control = FirstControlCharacter(text);
  LOOKOUT_CHECK(control == std::string::npos)
      << "camera '" << PrintableText(text) << "': a control character at position " << control + 1
      << " (a source is a URL, a device, a pipeline or a file name)";
  SourceSpec spec;
  spec.text = text;
  if (StartsWith(text, "v4l2://")) {
    spec.kind = SourceKind::kV4l2;
    std::string rest = text.substr(7);
    const size_t q = rest.find('?');
    if (q != std::string::npos) {
      spec.params = ParseQuery(text, rest.substr(q + 1));
      rest = rest.substr(0, q);
    }
    spec.target = rest;
    LOOKOUT_CHECK(StartsWith(spec.target, "/"))
        << "camera '" << text << "': expected a device path such as v4l2:///dev/video0";
    for (const auto& [key, value] : spec.params) {
      LOOKOUT_CHECK(key == "width" || key == "height" || key == "fps")
          << "camera '" << text << "': unknown parameter '" << key
          << "' (known: width, height, fps)";
      double number = 0.0;
      LOOKOUT_CHECK(ParseWhole(value, &number) && number > 0.0 && number < 1e5)
          << "camera '" << text << "': " << key << " must be a positive number, got '" << value
          << "'";
    }
  } else if (StartsWith(text, "rtsp://") || StartsWith(text, "rtsps://")) {
    spec.kind = SourceKind::kRtsp;
    spec.target = text;
  } else if (StartsWith(text, "gst:")) {
    spec.kind = SourceKind::kGstreamer;
    spec.target = text.substr(4);
  } else if (StartsWith(text, "file:")) {
    spec.kind = SourceKind::kFile;
    spec.target = StartsWith(text, "file://") ? text.substr(7) : text.substr(5);
  } else if (StartsWith(text, "ffmpeg:")) {
    spec.kind = SourceKind::kFfmpeg;
    spec.target = text.substr(7);
  } else if (text.find("://") != std::string::npos) {
    spec.kind = SourceKind::kFfmpeg;
    spec.target = text;
  } else {
    LOOKOUT_CHECK(false) << "camera '" << text
                         << "': unknown kind of source; expected rtsp://..., v4l2:///dev/videoN, "
                            "gst:PIPELINE, file:PATH or ffmpeg:URL";
  }
  LOOKOUT_CHECK(!spec.target.empty()) << "camera '" << text << "': nothing after the scheme";
  return spec;
}

const char* SourceKindName(SourceKind kind) {
  switch (kind) {
    case SourceKind::kV4l2:
      return "V4L2 camera";
    case SourceKind::kRtsp:
      return "RTSP stream";
    case SourceKind::kGstreamer:
      return "GStreamer pipeline";
    case SourceKind::kFile:
      return "video file";
    case SourceKind::kFfmpeg:
      return "FFmpeg stream";
  }
  return "source";
}

}  // namespace lookout
