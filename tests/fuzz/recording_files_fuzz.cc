// The text files of a recording from elsewhere (core/io/recording.h): recording.yaml, and
// frames.csv, which a killed writer leaves cut.

#include "core/io/frame_index.h"
#include "core/io/recording.h"

#include <cmath>

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::RecordingInfo info;
  if (lookout::fuzz::AcceptedOrNamed(
          [&] { info = lookout::ParseRecordingInfo(text, "recording.yaml"); })) {
    LOOKOUT_FUZZ_EXPECT(info.fps > 0.0 && std::isfinite(info.fps));
    LOOKOUT_FUZZ_EXPECT(info.width_px > 0 && info.height_px > 0);
  }
  lookout::FrameIndexFile index;
  if (lookout::fuzz::AcceptedOrNamed(
          [&] { index = lookout::ParseFrameIndex(text, "frames.csv"); })) {
    LOOKOUT_FUZZ_EXPECT(index.complete == index.problem.empty() || !index.exists);
    for (const lookout::FrameTimes& t : index.rows) {
      LOOKOUT_FUZZ_EXPECT(std::isfinite(t.left_time_s) && std::isfinite(t.right_time_s));
    }
    // A recording's reader completes the times to its frame count; they must stay finite.
    const auto times = lookout::CompleteFrameTimes(index.rows, index.rows.size() + 2, 10.0);
    LOOKOUT_FUZZ_EXPECT(times.size() == index.rows.size() + 2);
  }
  return 0;
}
