#include "live/frame_code.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace lookout::testing {
namespace {

constexpr int kBlockPx = 16;
constexpr int kParityBits = 4;
// Cells of the data row: black, white, 24 data bits (most significant first), 4 parity bits,
// black. The two black sync cells give the dark reference level; the border gives the light one.
constexpr int kFirstDataCell = 2;
constexpr int kFirstParityCell = kFirstDataCell + kFrameCodeBits;
constexpr int kEndSyncCell = kFirstParityCell + kParityBits;
constexpr int kCells = kEndSyncCell + 1;
constexpr int kWidthBlocks = kCells + 2;  // one border block each side
constexpr int kHeightBlocks = 3;

// Parity bit p covers the data bits whose index is p modulo 4, so a burst of up to four wrong
// neighbouring blocks (a smeared macroblock row) is always caught.
std::vector<bool> CellBits(uint32_t code) {
  std::vector<bool> bits(kCells, false);
  bits[0] = true;
  bits[kEndSyncCell] = true;
  for (int i = 0; i < kFrameCodeBits; ++i) {
    const bool bit = (code >> (kFrameCodeBits - 1 - i)) & 1u;
    bits[kFirstDataCell + i] = bit;
    if (bit) bits[kFirstParityCell + i % kParityBits] = !bits[kFirstParityCell + i % kParityBits];
  }
  return bits;
}

cv::Rect BlockRect(int bx, int by) { return {bx * kBlockPx, by * kBlockPx, kBlockPx, kBlockPx}; }

// Mean grey level of a block's central 8x8 px, away from the ringing at its edges.
double BlockLevel(const cv::Mat& bgr, int bx, int by) {
  const cv::Rect inner(bx * kBlockPx + kBlockPx / 4, by * kBlockPx + kBlockPx / 4, kBlockPx / 2,
                       kBlockPx / 2);
  const cv::Scalar m = cv::mean(bgr(inner));
  return (m[0] + m[1] + m[2]) / 3.0;
}

}  // namespace

void StampFrameCode(cv::Mat* bgr, uint32_t code) {
  CV_Assert(bgr != nullptr && bgr->type() == CV_8UC3);
  CV_Assert(bgr->cols >= kWidthBlocks * kBlockPx && bgr->rows >= kHeightBlocks * kBlockPx);
  const cv::Scalar white(255, 255, 255), black(0, 0, 0);
  cv::rectangle(*bgr, cv::Rect(0, 0, kWidthBlocks * kBlockPx, kHeightBlocks * kBlockPx), white,
                cv::FILLED);
  const std::vector<bool> bits = CellBits(code & kFrameCodeMask);
  for (int i = 0; i < kCells; ++i) {
    if (bits[i]) cv::rectangle(*bgr, BlockRect(i + 1, 1), black, cv::FILLED);
  }
}

std::optional<uint32_t> ReadFrameCode(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols < kWidthBlocks * kBlockPx ||
      bgr.rows < kHeightBlocks * kBlockPx) {
    return std::nullopt;
  }
  // The border must be uniformly light and the sync cells dark, with real contrast between:
  // this is what keeps an ordinary image from reading as a code.
  std::vector<double> border;
  for (int bx = 0; bx < kWidthBlocks; ++bx) {
    border.push_back(BlockLevel(bgr, bx, 0));
    border.push_back(BlockLevel(bgr, bx, 2));
  }
  border.push_back(BlockLevel(bgr, 0, 1));
  border.push_back(BlockLevel(bgr, kWidthBlocks - 1, 1));
  const double light = *std::min_element(border.begin(), border.end());
  const double dark = std::max(BlockLevel(bgr, 1, 1), BlockLevel(bgr, kEndSyncCell + 1, 1));
  constexpr double kMinContrast = 80.0;
  if (light - dark < kMinContrast) return std::nullopt;
  const double threshold = 0.5 * (light + dark);
  // A cell this close to the threshold is a guess, not a reading.
  const double margin = 0.15 * (light - dark);

  std::vector<bool> bits(kCells);
  for (int i = 0; i < kCells; ++i) {
    const double level = BlockLevel(bgr, i + 1, 1);
    if (std::abs(level - threshold) < margin) return std::nullopt;
    bits[i] = level < threshold;
  }
  if (bits[1]) return std::nullopt;  // the white sync cell
  uint32_t code = 0;
  for (int i = 0; i < kFrameCodeBits; ++i)
    code = (code << 1) | (bits[kFirstDataCell + i] ? 1u : 0u);
  if (CellBits(code) != bits) return std::nullopt;  // a parity bit disagrees
  return code;
}

}  // namespace lookout::testing
