#pragma once

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

namespace lookout::testing {

// A frame number drawn into an image so that a client of a test stream can tell which frame it
// received, after H.264 or JPEG compression: one row of 16x16 px black and white blocks in the
// top-left corner (start sync, 24 data bits, 4 parity bits, end sync) inside a one-block white
// border, 528 x 48 px in all. The blocks sit on the 16 px macroblock grid so that an encoder
// keeps their edges. Images must be at least 528 x 48 px.
inline constexpr int kFrameCodeBits = 24;
inline constexpr uint32_t kFrameCodeMask = (1u << kFrameCodeBits) - 1;

// Draws the low 24 bits of `code` into `bgr` (CV_8UC3), over whatever is there.
void StampFrameCode(cv::Mat* bgr, uint32_t code);

// The code drawn by StampFrameCode, or nullopt when the image carries none: blocks missing, too
// little contrast, a sync block wrong or a parity bit failing.
std::optional<uint32_t> ReadFrameCode(const cv::Mat& bgr);

}  // namespace lookout::testing
