// Pre-processing speed on simulated frames at the dissertation's 720x480 and at 1080p:
// the baseline full-frame cv::bilateralFilter (d = 9) on the gray channel against Smooth() on
// the detection band only (120 rows at 720x480, 270 at 1080p: a quarter of the frame), the
// other filters on the full frame, ExtractChannel and AdjustColors. Arguments are width,
// height, OpenCV threads.
//   build/bench/preprocess_bench --benchmark_counters_tabular=true
#include "core/image/preprocess.h"
#include "core/sim/frame_renderer.h"
#include "core/util/resources.h"

#include <map>
#include <utility>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// The left frame of the demo scenario at this size, rendered once per size.
const cv::Mat& DemoFrame(int width, int height) {
  static std::map<std::pair<int, int>, cv::Mat> frames;
  cv::Mat& frame = frames[{width, height}];
  if (frame.empty()) {
    Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
    scenario.rig.camera.width_px = width;
    scenario.rig.camera.height_px = height;
    frame = StereoSimulator(scenario).Render(0).frame.left;
  }
  return frame;
}

// A quarter of the frame's rows around its middle: 120 of 480, 270 of 1080.
cv::Range DetectionBand(int height) { return cv::Range(height * 3 / 8, height * 5 / 8); }

struct Sized {
  int width, height;
  explicit Sized(const benchmark::State& state)
      : width(static_cast<int>(state.range(0))), height(static_cast<int>(state.range(1))) {
    cv::setNumThreads(static_cast<int>(state.range(2)));
  }
  ~Sized() { cv::setNumThreads(-1); }
};

void Label(benchmark::State& state, int band_rows) {
  state.counters["threads"] = static_cast<double>(state.range(2));
  state.counters["rows"] = band_rows;
}

void BM_BilateralFullFrameGray(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat gray = ExtractChannel(DemoFrame(size.width, size.height), DetectionChannel::kGray);
  cv::Mat out;
  for (auto _ : state) {
    cv::bilateralFilter(gray, out, 9, 25.0, 3.0);
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, size.height);
}

void BM_SmoothBilateralBandGray(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat gray = ExtractChannel(DemoFrame(size.width, size.height), DetectionChannel::kGray);
  SmoothingOptions options;
  options.method = Smoothing::kBilateral;
  options.bilateral_diameter_px = 9;
  const cv::Range band = DetectionBand(size.height);
  for (auto _ : state) {
    cv::Mat out = Smooth(gray, options, band);
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, band.size());
}

// Every method on the full gray frame through Smooth(); range(3) is the Smoothing value.
void BM_SmoothFullFrameGray(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat gray = ExtractChannel(DemoFrame(size.width, size.height), DetectionChannel::kGray);
  SmoothingOptions options;
  options.method = static_cast<Smoothing>(state.range(3));
  for (auto _ : state) {
    cv::Mat out = Smooth(gray, options);
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, size.height);
  state.counters["method"] = static_cast<double>(state.range(3));
}

void BM_ExtractChannel(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat& bgr = DemoFrame(size.width, size.height);
  const auto channel = static_cast<DetectionChannel>(state.range(3));
  for (auto _ : state) {
    cv::Mat out = ExtractChannel(bgr, channel);
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, size.height);
  state.counters["channel"] = static_cast<double>(state.range(3));
}

// cv::cvtColor for scale: what Eq. (8-1) by hand costs against OpenCV's own weights.
void BM_CvtColorGray(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat& bgr = DemoFrame(size.width, size.height);
  cv::Mat out;
  for (auto _ : state) {
    cv::cvtColor(bgr, out, cv::COLOR_BGR2GRAY);
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, size.height);
}

// Eq. (3-1) on the whole BGR right frame, with both band means taken each time.
void BM_AdjustColors(benchmark::State& state) {
  const Sized size(state);
  const cv::Mat& left = DemoFrame(size.width, size.height);
  cv::Mat right;
  left.convertTo(right, CV_8UC3, 0.85, 3.0);
  const cv::Range band = DetectionBand(size.height);
  for (auto _ : state) {
    cv::Mat out = AdjustColors(right, BandMean(left, band), BandMean(right, band));
    benchmark::DoNotOptimize(out.data);
  }
  Label(state, band.size());
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    b->Args({720, 480, threads});
    b->Args({1920, 1080, threads});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void SizesWith(benchmark::internal::Benchmark* b, std::initializer_list<int> values) {
  for (int threads : {1, 2}) {
    for (int value : values) {
      b->Args({720, 480, threads, value});
      b->Args({1920, 1080, threads, value});
    }
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_BilateralFullFrameGray)->Apply(Sizes);
BENCHMARK(BM_SmoothBilateralBandGray)->Apply(Sizes);
BENCHMARK(BM_SmoothFullFrameGray)->Apply([](benchmark::internal::Benchmark* b) {
  SizesWith(
      b, {static_cast<int>(Smoothing::kGaussian3), static_cast<int>(Smoothing::kMultiScaleGaussian),
          static_cast<int>(Smoothing::kMedian7), static_cast<int>(Smoothing::kBilateral)});
});
BENCHMARK(BM_ExtractChannel)->Apply([](benchmark::internal::Benchmark* b) {
  SizesWith(b, {static_cast<int>(DetectionChannel::kRed), static_cast<int>(DetectionChannel::kGray),
                static_cast<int>(DetectionChannel::kGrayEqualized)});
});
BENCHMARK(BM_CvtColorGray)->Apply(Sizes);
BENCHMARK(BM_AdjustColors)->Apply(Sizes);

}  // namespace
}  // namespace lookout

BENCHMARK_MAIN();
