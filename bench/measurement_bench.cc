// Speed of the measurement chain (rectify, pre-process, detect, match, triangulate) on
// simulator frames, against two baselines run on the same frames in the same process:
// OpenCV's StereoSGBM (dense disparity) and a full-frame bilateral filter (d = 9).
//   build/bench/measurement_bench --benchmark_counters_tabular=true
#include "core/pipeline/measurement.h"
#include "core/sim/frame_renderer.h"
#include "core/util/resources.h"

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// The demo's ships on a rig of the given size, a few frames rendered once per size.
struct Frames {
  StereoRig rig;
  std::vector<StereoFrame> frames;
};

const Frames& FramesAt(int width, int height, double hfov_deg, double baseline_m) {
  static std::map<int, Frames> cache;
  Frames& f = cache[width];
  if (f.frames.empty()) {
    Scenario s = LoadScenario(ResourcePath("scenarios/demo.yaml"));
    s.rig.camera.width_px = width;
    s.rig.camera.height_px = height;
    s.rig.camera.hfov_deg = hfov_deg;
    s.rig.baseline_m = baseline_m;
    const StereoSimulator sim(s);
    f.rig = sim.scene().rig();
    for (int i = 0; i < 4; ++i) f.frames.push_back(sim.Render(i * 10).frame);
  }
  return f;
}

const Frames& ForSize(const benchmark::State& state) {
  return state.range(0) == 720 ? FramesAt(720, 480, 43.0, 8.14) : FramesAt(1920, 1080, 20.0, 20.0);
}

void BM_Measurement(benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(1)));
  const Frames& f = ForSize(state);
  StereoMeasurement measurement(f.rig);
  const MeasurementOptions options;
  StageTimes sum;
  size_t i = 0, points = 0, salient = 0;
  for (auto _ : state) {
    const FrameResult r = measurement.Measure(f.frames[i++ % f.frames.size()], Attitude{}, options);
    sum.rectify_ms += r.times.rectify_ms;
    sum.preprocess_ms += r.times.preprocess_ms;
    sum.detect_ms += r.times.detect_ms;
    sum.match_ms += r.times.match_ms;
    sum.triangulate_ms += r.times.triangulate_ms;
    points += r.points.size();
    salient += r.salient.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rectify_ms"] = sum.rectify_ms / n;
  state.counters["preproc_ms"] = sum.preprocess_ms / n;
  state.counters["detect_ms"] = sum.detect_ms / n;
  state.counters["match_ms"] = sum.match_ms / n;
  state.counters["triang_ms"] = sum.triangulate_ms / n;
  state.counters["salient"] = salient / n;
  state.counters["points"] = points / n;
  cv::setNumThreads(-1);
}
BENCHMARK(BM_Measurement)
    ->Args({720, 1})
    ->Args({720, 2})
    ->Args({1920, 1})
    ->Args({1920, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_StereoSGBM(benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(1)));
  const Frames& f = ForSize(state);
  // A disparity range covering the same 150 m .. 20 km as the measurement (rounded up to 16).
  const double focal = f.rig.left.intrinsics.alpha_u;
  const int max_d = static_cast<int>(std::ceil(focal * f.rig.BaselineM() / 150.0 / 16.0)) * 16;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, max_d, 7);
  cv::Mat left, right, disparity;
  size_t i = 0;
  for (auto _ : state) {
    const StereoFrame& frame = f.frames[i++ % f.frames.size()];
    cv::cvtColor(frame.left, left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frame.right, right, cv::COLOR_BGR2GRAY);
    sgbm->compute(left, right, disparity);
    benchmark::DoNotOptimize(disparity.data);
  }
  state.counters["num_disparities"] = max_d;
  cv::setNumThreads(-1);
}
BENCHMARK(BM_StereoSGBM)
    ->Args({720, 1})
    ->Args({720, 2})
    ->Args({1920, 1})
    ->Args({1920, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_FullFrameBilateral(benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(1)));
  const Frames& f = ForSize(state);
  cv::Mat gray, out;
  cv::cvtColor(f.frames[0].left, gray, cv::COLOR_BGR2GRAY);
  for (auto _ : state) {
    cv::bilateralFilter(gray, out, 9, 25.0, 3.0);
    benchmark::DoNotOptimize(out.data);
  }
  cv::setNumThreads(-1);
}
BENCHMARK(BM_FullFrameBilateral)
    ->Args({720, 1})
    ->Args({1920, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace lookout

BENCHMARK_MAIN();
