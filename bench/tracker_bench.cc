// Tracker update per frame with 40 ships and 3000 verified points (issue goal: at most 1 ms),
// beside OpenCV's cv::partition clustering the same points as a baseline in the same run.
#include "core/track/tracker.h"

#include <cmath>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

namespace lookout {
namespace {

constexpr double kFocalPx = 914.0, kBaselineM = 8.14;

MeasuredPoint PointAt(double x, double h, double z, int polarity) {
  MeasuredPoint p;
  p.world_m = Eigen::Vector3d(x, h, z);
  p.height_m = h;
  p.range_m = std::hypot(x, z);
  p.match.polarity = polarity;
  p.match.disparity_px = static_cast<float>(kFocalPx * kBaselineM / z);
  p.left_px = Eigen::Vector2d(360.0 + kFocalPx * x / z, 240.0 - kFocalPx * (h - 20.0) / z);
  return p;
}

// 40 ships of 15 m on 10 bearings 4.6 deg apart, each at its own range (0.8-3.1 km; ships
// abreast at one range closer than the gap allowed in a hull count as one), 75 points each, all
// each on its own course; one frame's points at time t.
std::vector<MeasuredPoint> Frame(double t) {
  std::vector<MeasuredPoint> points;
  for (int ship = 0; ship < 40; ++ship) {
    const double b = (ship % 10 - 4.5) * 0.08, r = 800.0 + 60.0 * ship;
    const double x = r * std::sin(b) + (ship % 7 - 3) * 2.0 * t,
                 z = r * std::cos(b) + (ship % 5 - 2) * 3.0 * t;
    for (int e = 0; e < 15; ++e) {
      for (int k = 0; k < 5; ++k)
        points.push_back(PointAt(x + 1.0 * e, 3.0 + 2.0 * k, z, e % 2 ? 1 : -1));
    }
  }
  return points;
}

void BM_TrackerUpdate(benchmark::State& state) {
  std::vector<std::vector<MeasuredPoint>> frames;
  for (int f = 0; f < 300; ++f) frames.push_back(Frame(0.1 * f));
  Tracker tracker(kFocalPx, kBaselineM);
  TrackerOptions options;
  size_t f = 0, targets = 0;
  for (auto _ : state) {
    TrackerInput input;
    input.time_s = 0.1 * static_cast<double>(f);
    input.points = &frames[f % frames.size()];
    targets = tracker.Update(input, options).targets.size();
    ++f;
  }
  state.counters["points"] = static_cast<double>(frames[0].size());
  state.counters["targets"] = static_cast<double>(targets);
}
BENCHMARK(BM_TrackerUpdate)->Unit(benchmark::kMillisecond);

// Baseline: cv::partition on the same points with a like predicate (image distance and
// disparity), the library's generic clustering.
void BM_CvPartitionBaseline(benchmark::State& state) {
  const std::vector<MeasuredPoint> points = Frame(0.0);
  std::vector<cv::Point3f> p;
  for (const MeasuredPoint& m : points) {
    p.emplace_back(static_cast<float>(m.left_px.x()), static_cast<float>(m.left_px.y()),
                   m.match.disparity_px);
  }
  std::vector<int> labels;
  for (auto _ : state) {
    const int n = cv::partition(p, labels, [](const cv::Point3f& a, const cv::Point3f& b) {
      return std::abs(a.x - b.x) < 12.f && std::abs(a.y - b.y) < 10.f && std::abs(a.z - b.z) < 0.6f;
    });
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_CvPartitionBaseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lookout

BENCHMARK_MAIN();
