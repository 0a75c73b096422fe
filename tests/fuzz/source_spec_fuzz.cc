// Camera source specs (rtsp://, v4l2://, gst:, file:) and navigation endpoints (udp://,
// tcp://, serial://, gpsd://, file:), from the command line, session and rig files. An RTSP
// URL goes into a GStreamer pipeline: it must stay inside its quoted location, never add
// elements the user did not write.

#include "core/bridge/endpoint.h"
#include "core/live/frame_grabber.h"
#include "core/live/source_spec.h"
#include "core/util/number_text.h"

#include "fuzz_harness.h"

namespace {

// The value of `location=` as GStreamer's parser reads it: a double-quoted string with
// backslash escapes. Sets `rest` to what follows the closing quote.
std::string QuotedLocation(const std::string& pipeline, std::string* rest) {
  const std::string key = "rtspsrc location=\"";
  LOOKOUT_FUZZ_EXPECT(pipeline.compare(0, key.size(), key) == 0);
  std::string value;
  size_t i = key.size();
  for (; i < pipeline.size() && pipeline[i] != '"'; ++i) {
    if (pipeline[i] == '\\' && i + 1 < pipeline.size()) ++i;
    value += pipeline[i];
  }
  LOOKOUT_FUZZ_EXPECT(i < pipeline.size());
  *rest = pipeline.substr(i + 1);
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::SourceSpec spec;
  if (lookout::fuzz::AcceptedOrNamed([&] { spec = lookout::ParseSourceSpec(text); })) {
    LOOKOUT_FUZZ_EXPECT(!spec.target.empty());
    for (const auto& [key, value] : spec.params) {
      double number = 0.0;
      LOOKOUT_FUZZ_EXPECT(lookout::ParseWhole(value, &number));
    }
    if (spec.kind == lookout::SourceKind::kRtsp) {
      const lookout::GrabberOptions options;
      const std::string pipeline = lookout::RtspPipeline(spec.target, options);
      std::string rest;
      LOOKOUT_FUZZ_EXPECT(QuotedLocation(pipeline, &rest) == spec.target);
      const std::string written = lookout::RtspPipeline("rtsp://x", options);
      std::string expected_rest;
      QuotedLocation(written, &expected_rest);
      LOOKOUT_FUZZ_EXPECT(rest == expected_rest);
    }
  }
  lookout::fuzz::AcceptedOrNamed([&] { lookout::ParseEndpoint(text); });
  return 0;
}
