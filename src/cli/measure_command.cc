#include "cli/command.h"
#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/pipeline/measurement.h"
#include "core/pipeline/options_io.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/util/check.h"

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>

namespace lookout::cli {
namespace {

struct MeasureArgs {
  std::string recording;
  std::string output;
  std::string options_file;
  std::string attitude = "level";
  int64_t frames = -1;
};

void RunMeasure(const MeasureArgs& args, const GlobalOptions& global) {
  RecordingReader reader(args.recording);
  const StereoRig rig = LoadRig(reader.CalibrationPath());
  CheckRigFitsRecording(rig, reader.CalibrationPath(), reader);
  const MeasurementOptions options =
      args.options_file.empty() ? MeasurementOptions{} : LoadMeasurementOptions(args.options_file);
  OwnShipSetup setup;
  setup.attitude = args.attitude == "truth" ? AttitudeFrom::kTruth : AttitudeFrom::kLevel;
  const std::unique_ptr<OwnShipSource> own_ship = RecordingOwnShip(reader, setup);
  std::ofstream csv(args.output);
  if (!csv) throw Error(args.output + ": cannot write the points file");
  csv << "frame,time_s,u_px,v_px,disparity_px,polarity,x_m,y_m,z_m,range_m,bearing_deg\n";
  StereoMeasurement measurement(rig);
  const int64_t total =
      args.frames >= 0 ? std::min(args.frames, reader.frame_count()) : reader.frame_count();
  ProgressBar bar(global, "measuring");
  int64_t points = 0, frames = 0;
  double process_ms = 0.0;
  MatchStats sum;
  StereoFrame frame;
  while (frames < total && reader.ReadNext(&frame)) {
    const Attitude attitude = own_ship->At(frame).attitude.value_or(Attitude{});
    const FrameResult r = measurement.Measure(frame, attitude, options);
    process_ms += r.times.total_ms;
    sum.candidates += r.match_stats.candidates;
    sum.accepted += r.match_stats.accepted;
    for (const MeasuredPoint& p : r.points) {
      char line[256];
      std::snprintf(line, sizeof(line), "%lld,%.4f,%.2f,%.2f,%.4f,%d,%.2f,%.2f,%.2f,%.2f,%.3f\n",
                    static_cast<long long>(r.frame_index), r.time_s, p.left_px.x(), p.left_px.y(),
                    p.match.disparity_px, p.match.polarity, p.world_m.x(), p.world_m.y(),
                    p.world_m.z(), p.range_m, p.bearing_deg);
      csv << line;
    }
    points += static_cast<int64_t>(r.points.size());
    ++frames;
    bar.Update(frames, total);
  }
  csv.flush();
  if (!csv) throw Error(args.output + ": write failed (disk full?)");
  const double ms = frames > 0 ? process_ms / frames : 0.0;
  std::ostringstream text;
  text << "measured " << frames << " frames of " << args.recording << " -> " << args.output << "\n"
       << "  " << points << " verified 3D points (" << (frames ? double(points) / frames : 0.0)
       << " per frame) from " << sum.candidates << " salient points\n"
       << "  " << ms << " ms per frame in the measurement chain\n"
       << "  attitude: "
       << (args.attitude == "truth" ? "from truth.jsonl" : "level (no roll or pitch)") << "\n";
  Emit(global,
       {{"recording", args.recording},
        {"output", args.output},
        {"frames", frames},
        {"points", points},
        {"salient_points", sum.candidates},
        {"ms_per_frame", ms},
        {"attitude", args.attitude}},
       text.str());
}

}  // namespace

void AddMeasureCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<MeasureArgs>();
  CLI::App* sub = app.add_subcommand(
      "measure", "Detect, match and triangulate every frame: verified 3D points to a CSV file");
  sub->add_option("recording", args->recording, "Recording directory")->required();
  sub->add_option("-o,--output", args->output, "Points CSV to write")->required();
  sub->add_option("--options", args->options_file, "Measurement options (YAML)");
  sub->add_option("--attitude", args->attitude,
                  "Own-ship attitude for the world frame: level, or truth (simulated recordings)")
      ->check(CLI::IsMember({"level", "truth"}));
  sub->add_option("--frames", args->frames, "Measure only the first N frames")
      ->check(CLI::NonNegativeNumber);
  sub->callback([args, &global] { RunMeasure(*args, global); });
}

}  // namespace lookout::cli
