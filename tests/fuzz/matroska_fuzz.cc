// The recording reader (core/io/recording.h) on a mutated left video: a recording copied from
// elsewhere, cut by a full disk or damaged on a USB stick. The input is left.mkv of a 3-frame
// 32x24 recording whose recording.yaml and right.mkv are kept whole (matroska_recording/).
// FFmpeg is not instrumented; what is fuzzed is how the reader takes what FFmpeg makes of it:
// counts, sizes, formats, frames missing or out of place.

#include "core/io/recording.h"
#include "core/io/stereo_frame.h"

#include <filesystem>
#include <fstream>

#include "fuzz_harness.h"
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// A recording folder of this process: the kept recording.yaml and right.mkv, and left.mkv
// rewritten with each input.
const fs::path& RecordingDir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("lookout-matroska-fuzz-" + std::to_string(getpid()));
    fs::create_directories(d);
    for (const char* name : {"recording.yaml", "right.mkv"}) {
      fs::copy_file(fs::path(LOOKOUT_MATROSKA_RECORDING) / name, d / name,
                    fs::copy_options::overwrite_existing);
    }
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fs::path& dir = RecordingDir();
  std::ofstream(dir / "left.mkv", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  fs::remove(dir / "frames.csv");  // rebuilt from the videos by every open
  lookout::fuzz::AcceptedOrNamed([&] {
    lookout::RecordingReader reader(dir.string());
    const lookout::RecordingInfo& info = reader.info();
    // The right video has 3 frames; the left may have one more (a killed writer's).
    LOOKOUT_FUZZ_EXPECT(reader.frame_count() >= 0 && reader.frame_count() <= 4);
    lookout::StereoFrame frame;
    int64_t read = 0;
    while (reader.ReadNext(&frame)) {
      LOOKOUT_FUZZ_EXPECT(frame.index == read);
      LOOKOUT_FUZZ_EXPECT(frame.left.cols == info.width_px && frame.left.rows == info.height_px);
      LOOKOUT_FUZZ_EXPECT(frame.left.size() == frame.right.size());
      LOOKOUT_FUZZ_EXPECT(frame.left.type() == CV_8UC3 && frame.right.type() == CV_8UC3);
      ++read;
    }
    LOOKOUT_FUZZ_EXPECT(read == reader.frame_count());
    // Random access after the end: the last frame again, then the first.
    if (read > 0) {
      LOOKOUT_FUZZ_EXPECT(reader.Read(read - 1).index == read - 1);
      LOOKOUT_FUZZ_EXPECT(reader.Read(0).index == 0);
    }
  });
  return 0;
}
