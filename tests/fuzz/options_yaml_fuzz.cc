// Pipeline options files (`lookout process --options`, the GUI's options panel): accepted
// options write back to YAML that reads as the same options.

#include "core/pipeline/options_io.h"

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::PipelineOptions options;
  if (lookout::fuzz::AcceptedOrNamed(
          [&] { options = lookout::ParsePipelineOptions(text, "options.yaml"); })) {
    const std::string yaml = lookout::FormatPipelineOptions(options);
    lookout::PipelineOptions again;
    LOOKOUT_FUZZ_EXPECT(lookout::fuzz::AcceptedOrNamed(
        [&] { again = lookout::ParsePipelineOptions(yaml, "written.yaml"); }));
    LOOKOUT_FUZZ_EXPECT(lookout::FormatPipelineOptions(again) == yaml);
  }
  return 0;
}
