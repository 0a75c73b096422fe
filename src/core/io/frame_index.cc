#include "core/io/frame_index.h"

#include "core/util/check.h"
#include "core/util/number_text.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string_view>

namespace lookout {
namespace {

// Parses "index,left_time_s,right_time_s"; false when malformed or the index is not `expected`.
bool ParseRow(std::string_view line, int64_t expected_index, FrameTimes* times) {
  const size_t comma1 = line.find(',');
  if (comma1 == std::string_view::npos) return false;
  const size_t comma2 = line.find(',', comma1 + 1);
  if (comma2 == std::string_view::npos) return false;
  if (line.find(',', comma2 + 1) != std::string_view::npos) return false;
  int64_t index = -1;
  if (!ParseWhole(line.substr(0, comma1), &index) || index != expected_index) return false;
  if (!ParseWhole(line.substr(comma1 + 1, comma2 - comma1 - 1), &times->left_time_s)) return false;
  if (!ParseWhole(line.substr(comma2 + 1), &times->right_time_s)) return false;
  return std::isfinite(times->left_time_s) && std::isfinite(times->right_time_s);
}

}  // namespace

std::string FormatFrameIndexLine(int64_t index, const FrameTimes& times) {
  char buffer[96];
  const int length =
      std::snprintf(buffer, sizeof(buffer), "%lld,%.6f,%.6f\n", static_cast<long long>(index),
                    times.left_time_s, times.right_time_s);
  LOOKOUT_CHECK(length > 0 && length < static_cast<int>(sizeof(buffer)))
      << "frame time out of range: " << times.left_time_s << ", " << times.right_time_s;
  return std::string(buffer, static_cast<size_t>(length));
}

FrameIndexFile ReadFrameIndex(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return FrameIndexFile{};
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  return ParseFrameIndex(text, path);
}

FrameIndexFile ParseFrameIndex(std::string_view all, const std::string& path) {
  FrameIndexFile result;
  if (all.empty()) return result;
  result.exists = true;

  const std::string_view header_text(kFrameIndexHeader);
  size_t line_start = all.find('\n');
  if (line_start == std::string_view::npos) {
    // Only a (possibly cut) header: the writer was killed before the first frame.
    LOOKOUT_CHECK(header_text.substr(0, all.size()) == StripCarriageReturn(all))
        << "frame index '" << path << "' does not start with the header '" << kFrameIndexHeader
        << "'; it is not a Lookout frames.csv (delete it to rebuild the index from the videos)";
    result.problem = "its header line is cut";
    return result;
  }
  const std::string_view header = StripCarriageReturn(all.substr(0, line_start));
  LOOKOUT_CHECK(header == header_text)
      << "frame index '" << path << "' has the header '" << header << "', expected '"
      << kFrameIndexHeader
      << "'; it is not a Lookout frames.csv (delete it to rebuild the index from the videos)";
  ++line_start;

  while (line_start < all.size()) {
    const size_t line_end = all.find('\n', line_start);
    const int64_t row = static_cast<int64_t>(result.rows.size());
    if (line_end == std::string_view::npos) {
      result.problem = "its last line (frame " + std::to_string(row) + ") is cut";
      return result;
    }
    FrameTimes times;
    if (!ParseRow(StripCarriageReturn(all.substr(line_start, line_end - line_start)), row,
                  &times)) {
      result.problem = "line " + std::to_string(row + 2) + " is not '" + std::to_string(row) +
                       ",<left_time_s>,<right_time_s>'";
      return result;
    }
    result.rows.push_back(times);
    line_start = line_end + 1;
  }
  result.complete = true;
  return result;
}

std::vector<FrameTimes> CompleteFrameTimes(std::vector<FrameTimes> rows, int64_t frame_count,
                                           double fps) {
  LOOKOUT_CHECK_GE(frame_count, 0) << "frame count must not be negative";
  LOOKOUT_CHECK(fps > 0.0) << "fps must be positive, got " << fps;
  if (static_cast<int64_t>(rows.size()) >= frame_count) {
    rows.resize(static_cast<size_t>(frame_count));
    return rows;
  }
  const int64_t known = static_cast<int64_t>(rows.size());
  const FrameTimes last = known > 0 ? rows.back() : FrameTimes{};
  rows.reserve(static_cast<size_t>(frame_count));
  for (int64_t index = known; index < frame_count; ++index) {
    // With no known row, index / fps; else continue from the last known time.
    const double offset_s =
        known > 0 ? static_cast<double>(index - known + 1) / fps : static_cast<double>(index) / fps;
    rows.push_back({last.left_time_s + offset_s, last.right_time_s + offset_s});
  }
  return rows;
}

}  // namespace lookout
