#pragma once

#include "core/util/parameters.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

struct SalientOptions {
  int window_px = 15;      // moving-average window along the scan line, odd, 3..101
  double min_area = 30.0;  // area between intensity and its average, each side (ch. 3.2)
  int row_step = 1;        // scan every n-th row
  // Throws lookout::Error naming the bad field.
  void Check() const;
};

// Keys, descriptions, units and ranges of SalientOptions (GUIDE §2).
const ParameterTable<SalientOptions>& SalientParameters();

// A point where a scan line's intensity crosses its moving average with enough area on both
// sides (ch. 3.2, Fig. 3-3 and 5-5).
struct SalientPoint {
  float u = 0.0f;         // sub-pixel column of the crossing
  int v = 0;              // row
  int polarity = 0;       // +1: intensity rises left to right (dark to bright), -1: falls (ch. 6.4)
  float area_before = 0;  // area of the run before the crossing
  float area_after = 0;   // area of the run after it
};

// Salient points on rows [rows.start, rows.end) of an 8-bit single-channel image.
std::vector<SalientPoint> DetectSalientPoints(const cv::Mat& channel, const SalientOptions& options,
                                              const cv::Range& rows);

}  // namespace lookout
