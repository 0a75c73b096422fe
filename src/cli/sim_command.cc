#include "cli/command.h"
#include "core/sim/scenario.h"
#include "core/sim/simulate.h"

#include <chrono>
#include <memory>
#include <sstream>

namespace lookout::cli {
namespace {

struct SimArgs {
  std::string scenario;
  std::string out_dir;
  int64_t frames = -1;
  int threads = 0;
};

void RunSim(const SimArgs& args, const GlobalOptions& global) {
  const Scenario scenario = LoadScenario(args.scenario);
  SimulateOptions options;
  options.max_frames = args.frames;
  options.threads = args.threads;
  ProgressBar bar(global, "simulating");
  const auto start = std::chrono::steady_clock::now();
  const int64_t written =
      SimulateRecording(scenario, args.out_dir, options, [&bar](int64_t done, int64_t total) {
        bar.Update(done, total);
        return true;
      });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double ms_per_frame = written > 0 ? 1000.0 * seconds / written : 0.0;
  std::ostringstream text;
  text << "wrote " << written << " stereo frames (" << scenario.rig.camera.width_px << "x"
       << scenario.rig.camera.height_px << ", " << scenario.fps << " fps, "
       << scenario.targets.size() << " targets) to " << args.out_dir << "\n"
       << "  " << ms_per_frame << " ms per stereo frame, rendering and encoding\n";
  Emit(global,
       {{"recording", args.out_dir},
        {"frames", written},
        {"width_px", scenario.rig.camera.width_px},
        {"height_px", scenario.rig.camera.height_px},
        {"fps", scenario.fps},
        {"targets", scenario.targets.size()},
        {"ms_per_frame", ms_per_frame}},
       text.str());
}

}  // namespace

void AddSimCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* sub = app.add_subcommand(
      "sim", "Render a scenario (YAML) into a stereo recording with ground truth (truth.jsonl)");
  sub->add_option("scenario", args->scenario, "Scenario file, e.g. resources/scenarios/demo.yaml")
      ->required();
  sub->add_option("-o,--output", args->out_dir, "Recording directory to write")->required();
  sub->add_option("--frames", args->frames, "Render only the first N frames")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", args->threads, "Render threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([args, &global] { RunSim(*args, global); });
}

}  // namespace lookout::cli
