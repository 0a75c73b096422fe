#include "cli/command.h"
#include "core/sim/calibration_session.h"
#include "core/sim/scenario.h"

#include <memory>
#include <sstream>

#include <opencv2/core/utility.hpp>

namespace lookout::cli {
namespace {

struct SimCalibrationArgs {
  std::string scenario;
  std::string out_dir;
  CalibrationSessionSpec spec;
  int threads = 0;
};

void RunSimCalibration(const SimCalibrationArgs& args, const GlobalOptions& global) {
  const Scenario scenario = LoadScenario(args.scenario);
  CheckNamingFlags([&args] { args.spec.Check(); });
  if (args.threads > 0) cv::setNumThreads(args.threads);
  CalibrationSessionSummary summary;
  {
    ProgressBar bar(global, "rendering");
    summary =
        RenderCalibrationSession(scenario, args.spec, args.out_dir,
                                 [&bar](int64_t done, int64_t total) { bar.Update(done, total); });
  }
  const CalibrationSessionSpec& spec = args.spec;
  std::ostringstream text;
  text << "wrote a calibration session to " << args.out_dir << " in " << summary.seconds << " s\n"
       << "  board: " << spec.board.cols << "x" << spec.board.rows << " inner corners, "
       << spec.board.square_m * 1000.0 << " mm squares; " << summary.board_images[0] << " left and "
       << summary.board_images[1] << " right images, " << summary.corners_per_image
       << " corners each (board/corners_truth.csv)\n"
       << "  landmarks: " << spec.landmarks << " surveyed boards at " << spec.min_landmark_range_m
       << " to " << spec.max_landmark_range_m << " m (landmarks/survey.csv)\n";
  for (int c = 0; c < 2; ++c) {
    text << "    " << SideName(static_cast<Side>(c)) << ": " << summary.landmarks_seen[c]
         << " landmarks and " << summary.hull_markers_seen[c] << " hull markers in view\n";
  }
  text << "    " << summary.landmarks_seen_by_both << " landmarks seen by both cameras\n"
       << "  truth: rig_truth.yaml; what is where: session.yaml\n";
  Emit(global,
       {{"session", args.out_dir},
        {"board_images", {summary.board_images[0], summary.board_images[1]}},
        {"corners_per_image", summary.corners_per_image},
        {"landmarks", spec.landmarks},
        {"landmarks_seen",
         {{"left", summary.landmarks_seen[0]}, {"right", summary.landmarks_seen[1]}}},
        {"hull_markers_seen",
         {{"left", summary.hull_markers_seen[0]}, {"right", summary.hull_markers_seen[1]}}},
        {"landmarks_seen_by_both", summary.landmarks_seen_by_both},
        {"files", summary.files},
        {"seconds", summary.seconds}},
       text.str());
}

}  // namespace

void AddSimCalibrationCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<SimCalibrationArgs>();
  CLI::App* sub = app.add_subcommand(
      "sim-calibration",
      "Render a calibration session for a scenario's rig: board images per camera and surveyed"
      " landmarks, with exact pixels as ground truth");
  sub->add_option("scenario", args->scenario,
                  "Scenario file, e.g. resources/scenarios/calibration/dissertation_rig.yaml")
      ->required();
  sub->add_option("-o,--output", args->out_dir, "Session folder to write")->required();
  sub->add_option("--views", args->spec.views, "Board images per camera")->capture_default_str();
  sub->add_option("--landmarks", args->spec.landmarks, "Surveyed landmark boards")
      ->capture_default_str();
  sub->add_option("--seed", args->spec.seed, "Seed of the board poses and landmark places")
      ->capture_default_str();
  sub->add_option("--survey-noise-m", args->spec.survey_noise_m,
                  "S.d. per axis of the errors added to the written survey coordinates")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "Render threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([args, &global] { RunSimCalibration(*args, global); });
}

}  // namespace lookout::cli
