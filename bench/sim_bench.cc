// Simulator speed: ms per stereo pair rendered, at the dissertation's 720x480 and at 1080p,
// on one core and on all; and the cost of writing a pair to a recording (FFV1).
//   build/bench/sim_bench --benchmark_counters_tabular=true
#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/frame_renderer.h"
#include "core/util/resources.h"

#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>

namespace lookout {
namespace {

Scenario DemoAt(int width, int height) {
  Scenario s = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  s.rig.camera.width_px = width;
  s.rig.camera.height_px = height;
  return s;
}

void BM_RenderStereoPair(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  cv::setNumThreads(static_cast<int>(state.range(2)));
  const StereoSimulator sim(DemoAt(width, height));
  int frame = 0;
  for (auto _ : state) {
    SimulatedFrame f = sim.Render(frame++ % sim.FrameCount());
    benchmark::DoNotOptimize(f.frame.left.data);
  }
  state.counters["threads"] = static_cast<double>(state.range(2));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_RenderStereoPair)
    ->Args({720, 480, 1})
    ->Args({720, 480, 2})
    ->Args({1920, 1080, 1})
    ->Args({1920, 1080, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WriteStereoPair(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const StereoSimulator sim(DemoAt(width, height));
  const SimulatedFrame f = sim.Render(0);
  const auto dir = std::filesystem::temp_directory_path() / "lookout_bench_recording";
  std::filesystem::remove_all(dir);
  RecordingInfo info;
  info.width_px = width;
  info.height_px = height;
  {
    RecordingWriter writer(dir.string(), info, RigToYaml(sim.scene().rig()));
    for (auto _ : state) writer.Write(f.frame);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriteStereoPair)
    ->Args({720, 480})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace lookout

BENCHMARK_MAIN();
