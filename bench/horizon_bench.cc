// Sea-sky line detection speed on simulated sea frames (glitter, roll 8 deg) at the
// dissertation's 720x480 and at 1080p, on one core (cv::setNumThreads(1)):
//   full_search  no previous line: shrink, smooth, Sobel, Hough, refine (the first frame)
//   tracked      the band predicted from the last frames (every later frame)
// Baseline in the same process: the full-frame cv::bilateralFilter (d = 9) of the gray frame
// that ch. 7.3.2 starts with; x_bilateral is each case's median time over the baseline's,
// both timed back to back in this process.
//   build/bench/horizon_bench --benchmark_counters_tabular=true
#include "core/horizon/sea_sky_line.h"
#include "core/image/preprocess.h"
#include "core/sim/frame_renderer.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

struct SeaFrame {
  cv::Mat image;
  double u0 = 0.0;
};

// A sea frame of this size, rendered once per size.
const SeaFrame& Frame(int width, int height) {
  static std::map<std::pair<int, int>, SeaFrame> frames;
  SeaFrame& frame = frames[{width, height}];
  if (frame.image.empty()) {
    Scenario s = ParseScenario(
        "duration_s: 1\nseed: 4\nown_ship: {roll: {amplitude_deg: 8, phase_deg: 90}}\n"
        "environment: {sun: {elevation_deg: 25, azimuth_deg: 40}, sea_state: 4, glitter: 1}\n",
        "horizon_bench.yaml");
    s.rig.camera.width_px = width;
    s.rig.camera.height_px = height;
    const StereoSimulator sim(s);
    frame.image = sim.Render(0).frame.left;
    frame.u0 = sim.scene().rig().left.intrinsics.u0;
  }
  return frame;
}

// Median wall time of 7 runs of `run`, ms.
template <typename F>
double MedianMs(F run) {
  std::vector<double> ms;
  for (int i = 0; i < 7; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + 3, ms.end());
  return ms[3];
}

// The baseline's time per frame on one core, ms.
double BilateralMs(int width, int height) {
  static std::map<std::pair<int, int>, double> cache;
  auto it = cache.find({width, height});
  if (it != cache.end()) return it->second;
  const cv::Mat gray = ExtractChannel(Frame(width, height).image, DetectionChannel::kGray);
  cv::Mat out;
  return cache[{width, height}] = MedianMs([&] { cv::bilateralFilter(gray, out, 9, 25.0, 3.0); });
}

// Counters: the case's own median time, the baseline's, and their ratio (timed back to back).
template <typename F>
void Report(benchmark::State& state, int width, int height, const SeaSkyLine& line, F run) {
  const double ms = MedianMs(run), baseline = BilateralMs(width, height);
  state.counters["found"] = line.found ? 1 : 0;
  state.counters["median_ms"] = ms;
  state.counters["bilateral_ms"] = baseline;
  state.counters["x_bilateral"] = ms / baseline;
}

void BM_BilateralFullFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const cv::Mat gray = ExtractChannel(Frame(w, h).image, DetectionChannel::kGray);
  cv::Mat out;
  for (auto _ : state) {
    cv::bilateralFilter(gray, out, 9, 25.0, 3.0);
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_SeaSkyLineFullSearch(benchmark::State& state) {
  cv::setNumThreads(1);
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const SeaFrame& frame = Frame(w, h);
  SeaSkyLineDetector detector(frame.u0);
  const SeaSkyLineOptions options;
  SeaSkyLine line;
  const auto run = [&] {
    detector.Reset();
    line = detector.Detect(frame.image, options);
    benchmark::DoNotOptimize(line.v_px);
  };
  for (auto _ : state) run();
  Report(state, w, h, line, run);
}

void BM_SeaSkyLineTracked(benchmark::State& state) {
  cv::setNumThreads(1);
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const SeaFrame& frame = Frame(w, h);
  SeaSkyLineDetector detector(frame.u0);
  const SeaSkyLineOptions options;
  SeaSkyLine line = detector.Detect(frame.image, options);
  const auto run = [&] {
    line = detector.Detect(frame.image, options);
    benchmark::DoNotOptimize(line.v_px);
  };
  for (auto _ : state) run();
  Report(state, w, h, line, run);
}

BENCHMARK(BM_BilateralFullFrame)
    ->Args({720, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeaSkyLineFullSearch)
    ->Args({720, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeaSkyLineTracked)
    ->Args({720, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lookout

BENCHMARK_MAIN();
