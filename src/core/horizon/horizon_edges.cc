#include "core/horizon/horizon_edges.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

namespace lookout {

CoarseImage MakeCoarseImage(const cv::Mat& image, const SeaSkyLineOptions& options) {
  LOOKOUT_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC1)
      << "sea-sky line: the image must be 8-bit BGR or grey, got type " << image.type();
  CoarseImage out;
  out.scale =
      std::max(1, static_cast<int>(std::lround(double(image.cols) / options.coarse_width_px)));
  const int s = out.scale;
  const int w = image.cols / s, h = image.rows / s;
  LOOKOUT_CHECK(w >= 8 && h >= 8) << "sea-sky line: image " << image.cols << "x" << image.rows
                                  << " is too small for coarse_width_px "
                                  << options.coarse_width_px;
  cv::Mat small;
  if (s == 1) {
    small = image;
  } else {
    // Crop to a whole number of cells so that coarse pixel x covers full columns [s x, s x + s):
    // INTER_AREA then averages exactly those (and takes its fast integer path).
    cv::resize(image(cv::Rect(0, 0, w * s, h * s)), small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  }
  const cv::Mat gray =
      small.channels() == 3 ? ExtractChannel(small, DetectionChannel::kGray) : small;
  out.gray = Smooth(gray, options.smoothing);
  return out;
}

double ImageContrast(const cv::Mat& gray, double percentile) {
  int histogram[256] = {0};
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* row = gray.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) ++histogram[row[x]];
  }
  const double total = double(gray.total());
  // At least one pixel each end, so that percentile 0 gives the plain min and max.
  const double cut = std::max(1.0, total * percentile / 100.0);
  int low = 0, high = 255;
  for (double seen = 0.0; low < 255; ++low) {
    seen += histogram[low];
    if (seen >= cut) break;
  }
  for (double seen = 0.0; high > 0; --high) {
    seen += histogram[high];
    if (seen >= cut) break;
  }
  return std::max(0, high - low);
}

double SobelThreshold(double contrast, const SeaSkyLineOptions& options) {
  if (options.threshold_mode == EdgeThresholdMode::kThreeLevel) {
    if (contrast < options.low_contrast) return 25.0;
    if (contrast < options.high_contrast) return 50.0;
    return 75.0;
  }
  return std::clamp(options.threshold_ratio * contrast, options.min_threshold,
                    options.max_threshold);
}

HorizonEdges DetectHorizonEdges(const cv::Mat& gray, const SeaSkyLineOptions& options) {
  HorizonEdges edges;
  edges.contrast = ImageContrast(gray, options.contrast_percentile);
  edges.threshold = SobelThreshold(edges.contrast, options);
  const int w = gray.cols, h = gray.rows;
  // Largest response of the masks of Fig. 7-5 and the vertical / horizontal gradients.
  cv::Mat strength(h, w, CV_16SC1, cv::Scalar(0));
  cv::Mat grad_u(h, w, CV_16SC1, cv::Scalar(0)), grad_v(h, w, CV_16SC1, cv::Scalar(0));
  for (int y = 1; y + 1 < h; ++y) {
    const uchar* p0 = gray.ptr<uchar>(y - 1);
    const uchar* p1 = gray.ptr<uchar>(y);
    const uchar* p2 = gray.ptr<uchar>(y + 1);
    short* s = strength.ptr<short>(y);
    short* gu = grad_u.ptr<short>(y);
    short* gv = grad_v.ptr<short>(y);
    for (int x = 1; x + 1 < w; ++x) {
      // (a) vertical edges [-1 0 1; -2 0 2; -1 0 1], (b) horizontal [-1 -2 -1; 0 0 0; 1 2 1].
      const int a =
          (p0[x + 1] + 2 * p1[x + 1] + p2[x + 1]) - (p0[x - 1] + 2 * p1[x - 1] + p2[x - 1]);
      const int b = (p2[x - 1] + 2 * p2[x] + p2[x + 1]) - (p0[x - 1] + 2 * p0[x] + p0[x + 1]);
      int m = std::max(std::abs(a), std::abs(b));
      if (options.diagonal_sobel) {
        // (c) [0 1 2; -1 0 1; -2 -1 0], (d) [-2 -1 0; -1 0 1; 0 1 2].
        const int c = p0[x] + 2 * p0[x + 1] - p1[x - 1] + p1[x + 1] - 2 * p2[x - 1] - p2[x];
        const int d = -2 * p0[x - 1] - p0[x] - p1[x - 1] + p1[x + 1] + p2[x] + 2 * p2[x + 1];
        m = std::max(m, std::max(std::abs(c), std::abs(d)));
      }
      s[x] = static_cast<short>(m);
      gu[x] = static_cast<short>(a);
      gv[x] = static_cast<short>(b);
    }
  }
  const double limit_deg =
      std::min(89.0, options.max_theta_deg + options.orientation_tolerance_deg);
  const double max_tan =
      options.orientation_tolerance_deg > 0.0 ? std::tan(limit_deg * CV_PI / 180.0) : 1e9;
  const int threshold = static_cast<int>(std::floor(edges.threshold));
  for (int y = 1; y + 1 < h; ++y) {
    const short* s = strength.ptr<short>(y);
    const short* above = strength.ptr<short>(y - 1);
    const short* below = strength.ptr<short>(y + 1);
    const short* gu = grad_u.ptr<short>(y);
    const short* gv = grad_v.ptr<short>(y);
    for (int x = 1; x + 1 < w; ++x) {
      if (s[x] <= threshold || gv[x] == 0) continue;
      // Steeper than θH's range (with the tolerance): cannot be on the sea-sky line.
      if (std::abs(gu[x]) > max_tan * std::abs(gv[x])) continue;
      if (options.thin_edges && (s[x] < above[x] || s[x] <= below[x])) continue;
      HorizonEdgePixel e;
      e.x = static_cast<float>(x);
      e.y = static_cast<float>(y);
      // The edge runs across its gradient: dv/du = -g_u / g_v.
      e.theta_rad = static_cast<float>(std::atan(-double(gu[x]) / gv[x]));
      e.polarity = gv[x] > 0 ? 1 : -1;
      edges.pixels.push_back(e);
    }
  }
  return edges;
}

}  // namespace lookout
