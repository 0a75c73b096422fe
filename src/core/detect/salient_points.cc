#include "core/detect/salient_points.h"

#include <cmath>

#include <opencv2/core/utility.hpp>

#include "core/util/check.h"

namespace lookout {

void SalientOptions::Check() const {
  LOOKOUT_CHECK(window_px >= 3 && window_px <= 101 && window_px % 2 == 1)
      << "salient.window_px must be odd and in [3, 101], got " << window_px;
  LOOKOUT_CHECK(min_area > 0.0 && std::isfinite(min_area))
      << "salient.min_area must be positive, got " << min_area;
  LOOKOUT_CHECK(row_step >= 1 && row_step <= 64) << "salient.row_step must be in [1, 64], got " << row_step;
}

namespace {

// One scan line: difference to the centred moving average (window shrinks at the ends).
void DifferenceToAverage(const uchar* row, int width, int half, std::vector<float>* diff) {
  diff->resize(width);
  int sum = 0, lo = 0, hi = -1;  // running sum over [lo, hi]
  for (int u = 0; u < width; ++u) {
    const int want_lo = std::max(0, u - half), want_hi = std::min(width - 1, u + half);
    while (hi < want_hi) sum += row[++hi];
    while (lo < want_lo) sum -= row[lo++];
    (*diff)[u] = row[u] - static_cast<float>(sum) / static_cast<float>(hi - lo + 1);
  }
}

// Runs of one sign of (intensity - average): start column, end column, area.
struct Run {
  int start, end;
  float area;
};

// The salient points of row v.
void ScanRow(const cv::Mat& channel, int v, const SalientOptions& options, std::vector<float>* diff_buffer,
             std::vector<Run>* runs_buffer, std::vector<SalientPoint>* points) {
  std::vector<float>& diff = *diff_buffer;
  std::vector<Run>& runs = *runs_buffer;
  DifferenceToAverage(channel.ptr<uchar>(v), channel.cols, options.window_px / 2, &diff);
  runs.clear();
  int start = 0;
  float area = std::abs(diff[0]);
  for (int u = 1; u < channel.cols; ++u) {
    if ((diff[u] > 0.0f) != (diff[u - 1] > 0.0f)) {
      runs.push_back({start, u - 1, area});
      start = u;
      area = 0.0f;
    }
    area += std::abs(diff[u]);
  }
  runs.push_back({start, channel.cols - 1, area});
  // A crossing between two runs is salient when both areas reach the threshold.
  for (size_t i = 0; i + 1 < runs.size(); ++i) {
    const Run& before = runs[i];
    const Run& after = runs[i + 1];
    if (before.area < options.min_area || after.area < options.min_area) continue;
    const int u = before.end;
    const float d0 = diff[u], d1 = diff[u + 1];
    SalientPoint p;
    p.u = static_cast<float>(u) + d0 / (d0 - d1);  // zero of the linear interpolation
    p.v = v;
    p.polarity = d1 > d0 ? +1 : -1;
    p.area_before = before.area;
    p.area_after = after.area;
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
    std::vector<float> diff;
    std::vector<Run> runs;
    for (int i = range.start; i < range.end; ++i) {
      ScanRow(channel, first + i * options.row_step, options, &diff, &runs, &per_row[i]);
    }
  });
  std::vector<SalientPoint> points;
  for (const std::vector<SalientPoint>& row : per_row) points.insert(points.end(), row.begin(), row.end());
  return points;
}

}  // namespace lookout

namespace lookout {

const ParameterTable<SalientOptions>& SalientParameters() {
  using O = SalientOptions;
  static const ParameterTable<O> table = ParameterTable<O>()
      .Int("window_px", "Moving-average window along the scan line (odd), ch. 3.2", "px", 3, 101,
           [](O& o) -> int& { return o.window_px; })
      .Double("min_area", "Area between intensity and its average on each side of a crossing", "grey px", 0.001, 1e6,
              [](O& o) -> double& { return o.min_area; })
      .Int("row_step", "Scan every n-th row", "", 1, 64, [](O& o) -> int& { return o.row_step; });
  return table;
}

}  // namespace lookout
