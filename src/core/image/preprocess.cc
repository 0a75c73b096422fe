#include "core/image/preprocess.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// Every filter treats its input as a whole image: without BORDER_ISOLATED OpenCV would read
// pixels of a parent image past a view's edge, so a band's context would depend on how the
// caller's cv::Mat was made. BORDER_REFLECT_101 is OpenCV's default (…cb|abcd|cb…).
constexpr int kBorder = cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED;

// Resolves cv::Range::all() to every row and checks that the band lies inside the image.
cv::Range ResolveRows(const cv::Range& rows, int image_rows, const char* function) {
  if (rows == cv::Range::all()) return cv::Range(0, image_rows);
  LOOKOUT_CHECK(rows.start >= 0 && rows.start <= rows.end && rows.end <= image_rows)
      << function << ": row band [" << rows.start << ", " << rows.end
      << ") is not inside the image's rows [0, " << image_rows << ")";
  return rows;
}

void CheckSmoothInput(const cv::Mat& image) {
  LOOKOUT_CHECK(!image.empty()) << "Smooth: the image is empty";
  LOOKOUT_CHECK(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3))
      << "Smooth: the image must be 8-bit with 1 or 3 channels, got "
      << cv::typeToString(image.type());
}

// Eq. (8-1) with the dissertation's weights, in integers: n = 30 R + 59 G + 11 B + 50 is 100
// times the grey value plus a half, so n / 100 rounds half up; n <= 25550 fits 16 bits. The
// 128-bit OpenCV intrinsics (SSE2, NEON) do 16 pixels at a time, dividing by 100 as
// (n * 41944) >> 22, which equals n / 100 for every n <= 25550 (checked exhaustively, and
// preprocess_test.cc compares all 2^24 colours with Eq. (8-1)). Rows are split over OpenCV's
// threads (cv::setNumThreads), as its own filters are.
void GrayEq81Rows(const cv::Mat& bgr, cv::Mat& gray, const cv::Range& rows) {
  constexpr uint16_t kWeightB = 11, kWeightG = 59, kWeightR = 30, kHalf = 50;
#if CV_SIMD128
  constexpr uint16_t kInverse100 = 41944;  // 2^22 / 100, rounded up
  const cv::v_uint16x8 wb = cv::v_setall_u16(kWeightB), wg = cv::v_setall_u16(kWeightG),
                       wr = cv::v_setall_u16(kWeightR), half = cv::v_setall_u16(kHalf),
                       inverse = cv::v_setall_u16(kInverse100);
  // No lane can wrap or saturate: every partial sum is <= 25550. v_mul_wrap is a plain 16-bit
  // multiply; operator* saturates, at several times the cost.
  const auto weigh = [&](const cv::v_uint16x8& b, const cv::v_uint16x8& g,
                         const cv::v_uint16x8& r) {
    const cv::v_uint16x8 n =
        cv::v_mul_wrap(b, wb) + cv::v_mul_wrap(g, wg) + cv::v_mul_wrap(r, wr) + half;
    return cv::v_shr<6>(cv::v_mul_hi(n, inverse));  // mulhi is >> 16, then >> 6
  };
#endif
  for (int y = rows.start; y < rows.end; ++y) {
    const uint8_t* src = bgr.ptr<uint8_t>(y);
    uint8_t* dst = gray.ptr<uint8_t>(y);
    int x = 0;
#if CV_SIMD128
    for (; x + 16 <= bgr.cols; x += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(src + 3 * x, b, g, r);
      cv::v_uint16x8 b0, b1, g0, g1, r0, r1;
      cv::v_expand(b, b0, b1);
      cv::v_expand(g, g0, g1);
      cv::v_expand(r, r0, r1);
      cv::v_store(dst + x, cv::v_pack(weigh(b0, g0, r0), weigh(b1, g1, r1)));
    }
#endif
    for (; x < bgr.cols; ++x) {
      const uint8_t* p = src + 3 * x;
      const auto n =
          static_cast<uint16_t>(kWeightB * p[0] + kWeightG * p[1] + kWeightR * p[2] + kHalf);
      dst[x] = static_cast<uint8_t>(n / 100);
    }
  }
}

cv::Mat GrayEq81(const cv::Mat& bgr) {
  cv::Mat gray(bgr.size(), CV_8UC1);
  cv::parallel_for_(
      cv::Range(0, bgr.rows), [&](const cv::Range& rows) { GrayEq81Rows(bgr, gray, rows); },
      static_cast<double>(bgr.total()) / (1 << 16));
  return gray;
}

// One pass of the Fig. 5-3 mask. For ksize 3x3 and sigma 0 OpenCV takes the fixed kernel
// (1 2 1) / 4 per axis, and its 8-bit GaussianBlur is bit-exact fixed point (rounding half up)
// when the border is isolated, so this is (Σ mask·I + 8) / 16 with integer arithmetic.
void GaussianPass(const cv::Mat& src, cv::Mat& dst) {
  cv::GaussianBlur(src, dst, cv::Size(3, 3), 0.0, 0.0, kBorder);
}

// Smooths the whole of `image` (already checked).
cv::Mat SmoothWhole(const cv::Mat& image, const SmoothingOptions& options) {
  cv::Mat out;
  switch (options.method) {
    case Smoothing::kNone:
      out = image.clone();
      break;
    case Smoothing::kGaussian3:
      GaussianPass(image, out);
      break;
    case Smoothing::kMultiScaleGaussian: {
      // Recursive application (ch. 5.1): each pass rounds to 8 bits, as repeated 8-bit
      // filtering does. Two buffers, so no pass reads what it writes.
      cv::Mat other;
      GaussianPass(image, out);
      for (int pass = 1; pass < options.gaussian_passes; ++pass) {
        GaussianPass(out, other);
        std::swap(out, other);
      }
      break;
    }
    case Smoothing::kMedian7:
      // cv::medianBlur replicates the border; it reads nothing past the cv::Mat it is given.
      cv::medianBlur(image, out, 7);
      break;
    case Smoothing::kBilateral:
      // Eq. (5-1) to (5-3): OpenCV's weights are exp(-|p - s|^2 / (2 σd^2)) over the disc of
      // radius d / 2 and exp(-ΔI^2 / (2 σr^2)), exactly the f and g of the dissertation.
      cv::bilateralFilter(image, out, options.bilateral_diameter_px, options.bilateral_sigma_color,
                          options.bilateral_sigma_space, kBorder);
      break;
  }
  return out;
}

// Eq. (3-1) for one value x of a channel whose right mean is mr and left mean ml.
double AdjustValue(int x, double ml, double mr) {
  if (x >= mr) {
    // 255 - mr == 0 leaves only x == 255 == mr here, which Eq. (3-1) maps to ml.
    const double denominator = 255.0 - mr;
    return denominator > 0.0 ? x + (ml - mr) * (255.0 - x) / denominator : ml;
  }
  return x + (ml - mr) * x / mr;  // x < mr, so mr > 0
}

}  // namespace

void SmoothingOptions::Check() const {
  const int method_value = static_cast<int>(method);
  LOOKOUT_CHECK(method_value >= static_cast<int>(Smoothing::kNone) &&
                method_value <= static_cast<int>(Smoothing::kBilateral))
      << "smoothing.method must be one of none, gaussian3, multi_scale_gaussian, median7, "
         "bilateral (0 to 4), got "
      << method_value;
  LOOKOUT_CHECK(gaussian_passes >= 2 && gaussian_passes <= 8)
      << "smoothing.gaussian_passes must be in [2, 8], got " << gaussian_passes;
  LOOKOUT_CHECK(bilateral_diameter_px % 2 == 1 && bilateral_diameter_px >= 3 &&
                bilateral_diameter_px <= 15)
      << "smoothing.bilateral_diameter_px must be odd and in [3, 15], got "
      << bilateral_diameter_px;
  // Written so that NaN fails too.
  LOOKOUT_CHECK(bilateral_sigma_color > 0.0 && bilateral_sigma_color <= 255.0)
      << "smoothing.bilateral_sigma_color must be in (0, 255] grey levels, got "
      << bilateral_sigma_color;
  LOOKOUT_CHECK(bilateral_sigma_space > 0.0 && bilateral_sigma_space <= 50.0)
      << "smoothing.bilateral_sigma_space must be in (0, 50] px, got " << bilateral_sigma_space;
}

int SmoothingMarginRows(const SmoothingOptions& options) {
  switch (options.method) {
    case Smoothing::kNone:
      return 0;
    case Smoothing::kGaussian3:
      return 1;
    case Smoothing::kMultiScaleGaussian:
      return options.gaussian_passes;
    case Smoothing::kMedian7:
      return 3;
    case Smoothing::kBilateral:
      return options.bilateral_diameter_px / 2;
  }
  LOOKOUT_CHECK(false) << "SmoothingMarginRows: unknown smoothing method "
                       << static_cast<int>(options.method);
  return 0;
}

cv::Mat ExtractChannel(const cv::Mat& bgr, DetectionChannel channel) {
  LOOKOUT_CHECK(!bgr.empty() && bgr.type() == CV_8UC3)
      << "ExtractChannel: the image must be 8-bit BGR (8UC3), got "
      << (bgr.empty() ? std::string("an empty image") : cv::typeToString(bgr.type()));
  switch (channel) {
    case DetectionChannel::kRed: {
      cv::Mat red;
      cv::extractChannel(bgr, red, 2);
      return red;
    }
    case DetectionChannel::kGray:
      return GrayEq81(bgr);
    case DetectionChannel::kGrayEqualized: {
      cv::Mat equalized;
      cv::equalizeHist(GrayEq81(bgr), equalized);
      return equalized;
    }
  }
  LOOKOUT_CHECK(false) << "ExtractChannel: unknown detection channel " << static_cast<int>(channel);
  return cv::Mat();
}

cv::Mat Smooth(const cv::Mat& image, const SmoothingOptions& options, const cv::Range& rows) {
  options.Check();
  CheckSmoothInput(image);
  const cv::Range band = ResolveRows(rows, image.rows, "Smooth");
  if (band.start == 0 && band.end == image.rows) return SmoothWhole(image, options);

  cv::Mat result = image.clone();
  if (band.empty() || options.method == Smoothing::kNone) return result;
  // The band's rows read at most `margin` rows on either side; clipped at the image's edges,
  // where the border is extrapolated exactly as it is for the full frame. Row i of the band is
  // then computed from the same pixels, by the same code (same width, same vector lanes), as
  // row i of the full frame.
  const int margin = SmoothingMarginRows(options);
  const cv::Range context(std::max(0, band.start - margin),
                          std::min(image.rows, band.end + margin));
  const cv::Mat smoothed = SmoothWhole(image.rowRange(context), options);
  smoothed.rowRange(band.start - context.start, band.end - context.start)
      .copyTo(result.rowRange(band));
  return result;
}

cv::Mat Smooth(const cv::Mat& image, const SmoothingOptions& options) {
  return Smooth(image, options, cv::Range::all());
}

cv::Mat ColorAdjustmentTable(const cv::Scalar& left_mean, const cv::Scalar& right_mean,
                             int channels) {
  LOOKOUT_CHECK(channels >= 1 && channels <= 4)
      << "AdjustColors: the right image must have 1 to 4 channels, got " << channels;
  // One 256-entry table per channel, interleaved as cv::LUT wants for a multi-channel table.
  cv::Mat lut(1, 256, CV_8UC(channels));
  uint8_t* table = lut.ptr<uint8_t>();
  for (int c = 0; c < channels; ++c) {
    const double ml = left_mean[c], mr = right_mean[c];
    LOOKOUT_CHECK(ml >= 0.0 && ml <= 255.0 && mr >= 0.0 && mr <= 255.0)
        << "AdjustColors: channel " << c << " means must be in [0, 255], got left " << ml
        << ", right " << mr;
    for (int x = 0; x < 256; ++x) {
      // Rounded half up, then saturated (left_mean in [0, 255] keeps it in range anyway).
      table[x * channels + c] =
          cv::saturate_cast<uint8_t>(std::floor(AdjustValue(x, ml, mr) + 0.5));
    }
  }
  return lut;
}

cv::Mat AdjustColors(const cv::Mat& right, const cv::Scalar& left_mean,
                     const cv::Scalar& right_mean) {
  LOOKOUT_CHECK(!right.empty() && right.depth() == CV_8U && right.channels() <= 4)
      << "AdjustColors: the right image must be 8-bit with 1 to 4 channels, got "
      << (right.empty() ? std::string("an empty image") : cv::typeToString(right.type()));
  cv::Mat adjusted;
  cv::LUT(right, ColorAdjustmentTable(left_mean, right_mean, right.channels()), adjusted);
  return adjusted;
}

cv::Scalar BandMean(const cv::Mat& image, const cv::Range& rows, int row_step) {
  LOOKOUT_CHECK(!image.empty()) << "BandMean: the image is empty";
  LOOKOUT_CHECK(row_step >= 1) << "BandMean: row_step must be >= 1, got " << row_step;
  const cv::Range band = ResolveRows(rows, image.rows, "BandMean");
  LOOKOUT_CHECK(!band.empty()) << "BandMean: the row band [" << band.start << ", " << band.end
                               << ") is empty";
  // Every row_step-th row, as one image with a longer row step.
  const int count = (band.size() + row_step - 1) / row_step;
  const cv::Mat sampled(count, image.cols, image.type(), const_cast<uchar*>(image.ptr(band.start)),
                        image.step[0] * row_step);
  return cv::mean(sampled);
}

}  // namespace lookout

namespace lookout {

const ParameterTable<SmoothingOptions>& SmoothingParameters() {
  using O = SmoothingOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Choice("method", "Smoothing before detection (ch. 5)",
                  {"none", "gaussian3", "multiscale_gaussian", "median7", "bilateral"},
                  [](O& o) -> Smoothing& { return o.method; })
          .Int("gaussian_passes", "Passes of Fig. 5-3 for the multi-scale Gaussian", "", 2, 8,
               [](O& o) -> int& { return o.gaussian_passes; })
          .Int("bilateral_diameter_px", "Bilateral window, Eq. (5-1) (odd)", "px", 3, 15,
               [](O& o) -> int& { return o.bilateral_diameter_px; })
          .Double("bilateral_sigma_color", "Bilateral range sigma, Eq. (5-3)", "grey", 0.01, 255,
                  [](O& o) -> double& { return o.bilateral_sigma_color; })
          .Double("bilateral_sigma_space", "Bilateral space sigma, Eq. (5-2)", "px", 0.01, 50,
                  [](O& o) -> double& { return o.bilateral_sigma_space; });
  return table;
}

}  // namespace lookout
