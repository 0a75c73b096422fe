#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lookout {

// frames.csv of a recording (core/io/recording.h): a header line, then one line per stereo pair
// with the capture times of its two images, written and flushed frame by frame.
inline constexpr const char* kFrameIndexHeader = "index,left_time_s,right_time_s";

// Capture times of one stereo pair, seconds from the start of the recording.
struct FrameTimes {
  double left_time_s = 0.0;
  double right_time_s = 0.0;
};

// Formats the frames.csv line of pair `index`, newline included. Times keep microseconds (%.6f).
std::string FormatFrameIndexLine(int64_t index, const FrameTimes& times);

// What a frames.csv file holds. A killed writer can leave the last line cut; anything from the
// first bad line on is dropped and `complete` is false.
struct FrameIndexFile {
  bool exists = false;           // false when the file is missing or empty
  std::vector<FrameTimes> rows;  // the valid rows before the first bad one, row i = pair i
  bool complete = false;         // every line valid and the file ends with a newline
  std::string problem;           // why the file is not complete, for warnings; empty if it is
};

// Reads frames.csv at `path`. Throws lookout::Error naming the file when its header names other
// columns (not a Lookout frame index); a missing file, cut lines and bad rows are not errors.
FrameIndexFile ReadFrameIndex(const std::string& path);
// The same for the file's text; `label` names it in messages.
FrameIndexFile ParseFrameIndex(std::string_view text, const std::string& label);

// Returns `rows` cut or extended to `frame_count` rows. Extra rows continue from the last known
// time at 1 / fps per frame, so times stay increasing; with no rows, times are index / fps.
std::vector<FrameTimes> CompleteFrameTimes(std::vector<FrameTimes> rows, int64_t frame_count,
                                           double fps);

}  // namespace lookout
