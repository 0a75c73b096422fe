#pragma once

#include "core/util/parameters.h"

#include <opencv2/core.hpp>

namespace lookout {

// Which single channel salient points are detected on (ch. 3.2, ch. 8.1).
enum class DetectionChannel {
  kRed,            // the dissertation's original choice
  kGray,           // Eq. (8-1): 0.3 R + 0.59 G + 0.11 B
  kGrayEqualized,  // Eq. (8-1) then histogram equalisation
};

// Smoothing before detection (ch. 5).
enum class Smoothing {
  kNone,
  kGaussian3,           // the 3x3 mask of Fig. 5-3 (1 2 1 / 2 4 2 / 1 2 1) / 16
  kMultiScaleGaussian,  // Fig. 5-3 applied `gaussian_passes` times
  kMedian7,             // 7x7 median
  kBilateral,           // Eq. (5-1) to (5-3)
};

struct SmoothingOptions {
  Smoothing method = Smoothing::kBilateral;
  int gaussian_passes = 2;              // multi-scale Gaussian: number of passes, 2..8
  int bilateral_diameter_px = 9;        // window of Eq. (5-1), odd, 3..15
  double bilateral_sigma_color = 25.0;  // σr of Eq. (5-3), grey levels, (0, 255]
  double bilateral_sigma_space = 3.0;   // σd of Eq. (5-2), pixels, (0, 50]
  // Throws lookout::Error naming the bad field ("smoothing.<field> must be ..., got ...").
  // Every field is checked whatever `method` is, so a bad options file fails at once.
  void Check() const;
};

// Keys, descriptions, units and ranges of SmoothingOptions (GUIDE §2).
const ParameterTable<SmoothingOptions>& SmoothingParameters();

// Rows of context on each side that `options.method` reads to smooth one row: 0 for none,
// 1 for Fig. 5-3, `gaussian_passes` for the multi-scale Gaussian (one row per pass), 3 for
// the 7x7 median, bilateral_diameter_px / 2 for the bilateral filter.
int SmoothingMarginRows(const SmoothingOptions& options);

// Eq. (8-1) and friends: one 8-bit channel of an 8-bit BGR image. kGray is Eq. (8-1) with
// the dissertation's weights exactly, rounded half up: (30 R + 59 G + 11 B + 50) / 100 in
// integers (cv::cvtColor uses 0.299 / 0.587 / 0.114 instead). kGrayEqualized applies
// cv::equalizeHist to that. Throws lookout::Error when `bgr` is not CV_8UC3.
cv::Mat ExtractChannel(const cv::Mat& bgr, DetectionChannel channel);

// Smooths rows [rows.start, rows.end) of an 8-bit image (1 or 3 channels); the other rows are
// copied unchanged. Filtering only the band that detection uses is the fast edge-preserving
// path: a full-frame bilateral filter costs ~36 ms at 1080p. The band is filtered exactly as
// the full frame would be (its neighbourhood rows are read, not replicated): the result's band
// rows equal those of Smooth(image, options) bit for bit. cv::Range::all() means every row.
//
// Borders of the image (never of the band) are extrapolated as OpenCV does for each filter:
// BORDER_REFLECT_101 (…cb|abcd|cb…) for the Gaussians and the bilateral filter, replication for
// the median (cv::medianBlur has no other). `image` is treated as a whole image even when it is
// a view into a larger one. The bilateral window Ω of Eq. (5-1) is OpenCV's: the disc of radius
// bilateral_diameter_px / 2; on 3 channels the intensity difference of Eq. (5-3) is the sum of
// the per-channel absolute differences. Throws lookout::Error on a bad image, options or band.
cv::Mat Smooth(const cv::Mat& image, const SmoothingOptions& options, const cv::Range& rows);
cv::Mat Smooth(const cv::Mat& image, const SmoothingOptions& options);

// Eq. (3-1): maps each channel of `right` (8-bit, 1 to 4 channels, BGR order for colour) so
// that its mean `right_mean` becomes `left_mean`, with the piecewise-linear curve through
// (0, 0), (right_mean, left_mean) and (255, 255); rounded and saturated. The whole of `right`
// is mapped, with one 256-entry table per channel. Take the means with BandMean over the rows
// that matching uses. Where a piece of Eq. (3-1) would divide by zero (the lower piece when
// right_mean is 0, the upper when it is 255) it holds at most x = right_mean, which Eq. (3-1)
// maps to left_mean from either side; so a right mean of 255 moves 255 to left_mean, and one
// of 0 moves 0 there (only then are 0 and 255 not fixed).
// Eq. (3-1) moves the mean only approximately: its two pieces have different slopes
// (ml / mr below the mean, (255 - ml) / (255 - mr) above), so the adjusted mean falls short of
// left_mean by (slope below - slope above) * E[(x - mr)+]. On a band spanning sea and sky that
// leaves about a fifth to a third of the gap: within 2 levels for a 5 % gain mismatch, ~9
// levels of a 49-level gap (preprocess_test.cc, LargeGapsCloseByEq31sOwnAmountOnly).
// Throws lookout::Error when a mean is outside [0, 255] or `right` is not 8-bit.
cv::Mat AdjustColors(const cv::Mat& right, const cv::Scalar& left_mean,
                     const cv::Scalar& right_mean);
// The tables AdjustColors applies: 1 x 256 with `channels` channels, as cv::LUT takes them
// (for adjusting some rows of an image at a time, in place). Same checks as AdjustColors.
cv::Mat ColorAdjustmentTable(const cv::Scalar& left_mean, const cv::Scalar& right_mean,
                             int channels);
// Mean of each channel over a band of rows (cv::Range::all() means every row), taken on every
// `row_step`-th row of it from the first. Throws lookout::Error when the band is empty or
// outside the image.
cv::Scalar BandMean(const cv::Mat& image, const cv::Range& rows, int row_step = 1);

}  // namespace lookout
