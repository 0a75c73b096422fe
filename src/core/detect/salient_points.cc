#include "core/detect/salient_points.h"

#include "core/util/check.h"

#include <cmath>

#include <opencv2/core/utility.hpp>

namespace lookout {

void SalientOptions::Check() const {
  LOOKOUT_CHECK(window_px >= 3 && window_px <= 101 && window_px % 2 == 1)
      << "salient.window_px must be odd and in [3, 101], got " << window_px;
  LOOKOUT_CHECK(min_area > 0.0 && std::isfinite(min_area))
      << "salient.min_area must be positive, got " << min_area;
  LOOKOUT_CHECK(row_step >= 1 && row_step <= 64)
      << "salient.row_step must be in [1, 64], got " << row_step;
}

namespace {

// Areas are summed in fixed point, 1/256 of a grey level per pixel: integer sums keep the
// run loop's dependency chain at one cycle a pixel (a float sum is four).
constexpr float kAreaScale = 256.0f;

// Per-thread scratch of one scan line.
struct LineBuffers {
  std::vector<int> prefix;      // prefix[i]: sum of the first i intensities
  std::vector<float> diff;      // intensity - centred moving average
  std::vector<int> magnitude;   // |diff| in 1/256 grey levels
  std::vector<uchar> positive;  // diff > 0
  std::vector<int> run_end;     // last column of each run of one sign
  std::vector<int> run_area;    // its area, in 1/256 grey levels x px
};

// One scan line: difference to the centred moving average; the window shrinks at the ends.
// From prefix sums, so the interior loop has no branches and vectorises.
void DifferenceToAverage(const uchar* row, int width, int half, LineBuffers* b) {
  b->prefix.resize(width + 1);
  b->diff.resize(width);
  b->magnitude.resize(width);
  b->positive.resize(width);
  int* prefix = b->prefix.data();
  float* diff = b->diff.data();
  prefix[0] = 0;
  for (int u = 0; u < width; ++u) prefix[u + 1] = prefix[u] + row[u];
  const auto at_edge = [&](int u) {
    const int lo = std::max(0, u - half), hi = std::min(width - 1, u + half);
    diff[u] =
        row[u] - static_cast<float>(prefix[hi + 1] - prefix[lo]) / static_cast<float>(hi - lo + 1);
  };
  const int first = std::min(half, width), last = std::max(first, width - half);  // full windows
  for (int u = 0; u < first; ++u) at_edge(u);
  const float inverse = 1.0f / static_cast<float>(2 * half + 1);
  for (int u = first; u < last; ++u) {
    diff[u] = row[u] - static_cast<float>(prefix[u + half + 1] - prefix[u - half]) * inverse;
  }
  for (int u = last; u < width; ++u) at_edge(u);
  int* magnitude = b->magnitude.data();
  uchar* positive = b->positive.data();
  for (int u = 0; u < width; ++u) {
    magnitude[u] = static_cast<int>(std::abs(diff[u]) * kAreaScale + 0.5f);
    positive[u] = diff[u] > 0.0f;
  }
}

// Splits the line into runs of one sign of (intensity - average), branch-free: every column
// writes a candidate run end, and the count advances only where the sign changes.
int SplitRuns(int width, LineBuffers* b) {
  b->run_end.resize(width);
  b->run_area.resize(width);
  const int* magnitude = b->magnitude.data();
  const uchar* positive = b->positive.data();
  int* run_end = b->run_end.data();
  int* run_area = b->run_area.data();
  int runs = 0, area = magnitude[0];
  for (int u = 1; u < width; ++u) {
    const int change = positive[u] != positive[u - 1];
    run_end[runs] = u - 1;
    run_area[runs] = area;
    runs += change;
    area = (change ? 0 : area) + magnitude[u];
  }
  run_end[runs] = width - 1;
  run_area[runs] = area;
  return runs + 1;
}

// The salient points of row v: crossings between two runs whose areas both reach the threshold.
void ScanRow(const cv::Mat& channel, int v, const SalientOptions& options, LineBuffers* b,
             std::vector<SalientPoint>* points) {
  const int width = channel.cols;
  DifferenceToAverage(channel.ptr<uchar>(v), width, options.window_px / 2, b);
  const int runs = SplitRuns(width, b);
  const float* diff = b->diff.data();
  for (int i = 0; i + 1 < runs; ++i) {
    const float before = b->run_area[i] / kAreaScale, after = b->run_area[i + 1] / kAreaScale;
    if (before < options.min_area || after < options.min_area) continue;
    const int u = b->run_end[i];
    const float d0 = diff[u], d1 = diff[u + 1];
    SalientPoint p;
    p.u = static_cast<float>(u) + d0 / (d0 - d1);  // zero of the linear interpolation
    p.v = v;
    p.polarity = d1 > d0 ? +1 : -1;
    p.area_before = before;
    p.area_after = after;
    points->push_back(p);
  }
}

}  // namespace

std::vector<SalientPoint> DetectSalientPoints(const cv::Mat& channel, const SalientOptions& options,
                                              const cv::Range& rows) {
  options.Check();
  LOOKOUT_CHECK(channel.type() == CV_8UC1) << "salient points need an 8-bit single-channel image";
  const int first = std::max(0, rows.start), last = std::min(channel.rows, rows.end);
  const int count = first < last ? (last - first + options.row_step - 1) / options.row_step : 0;
  // Rows are independent: scan them in parallel, each into its own list, joined in row order.
  std::vector<std::vector<SalientPoint>> per_row(count);
  cv::parallel_for_(cv::Range(0, count), [&](const cv::Range& range) {
    LineBuffers buffers;
    for (int i = range.start; i < range.end; ++i) {
      ScanRow(channel, first + i * options.row_step, options, &buffers, &per_row[i]);
    }
  });
  std::vector<SalientPoint> points;
  for (const std::vector<SalientPoint>& row : per_row)
    points.insert(points.end(), row.begin(), row.end());
  return points;
}

}  // namespace lookout

namespace lookout {

const ParameterTable<SalientOptions>& SalientParameters() {
  using O = SalientOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Int("window_px", "Moving-average window along the scan line (odd), ch. 3.2", "px", 3,
               101, [](O& o) -> int& { return o.window_px; })
          .Double("min_area", "Area between intensity and its average on each side of a crossing",
                  "grey px", 0.001, 1e6, [](O& o) -> double& { return o.min_area; })
          .Int("row_step", "Scan every n-th row", "", 1, 64,
               [](O& o) -> int& { return o.row_step; });
  return table;
}

}  // namespace lookout
