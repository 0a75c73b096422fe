#include "cli/command.h"
#include "core/geometry/rig_io.h"
#include "core/io/recording.h"

#include <memory>
#include <sstream>

namespace lookout::cli {
namespace {

void RunInfo(const std::string& dir, const GlobalOptions& global) {
  RecordingReader reader(dir);
  const RecordingInfo& info = reader.info();
  const StereoRig rig = LoadRig(reader.CalibrationPath());
  const double duration_s = info.fps > 0 ? reader.frame_count() / info.fps : 0.0;
  std::ostringstream text;
  text << dir << "\n"
       << "  source:      " << info.source << "\n"
       << "  created:     " << info.created_utc << "\n"
       << "  frames:      " << reader.frame_count() << " stereo pairs, " << info.width_px << "x"
       << info.height_px << " at " << info.fps << " fps (" << duration_s << " s), "
       << info.video_codec << "\n"
       << "  rig:         baseline " << rig.BaselineM() << " m, height " << rig.HeightM()
       << " m, horizontal view " << rig.left.intrinsics.HfovDeg() << " deg\n"
       << "  truth:       " << (reader.HasTruth() ? "yes (truth.jsonl)" : "no") << "\n";
  if (reader.IndexWasRebuilt())
    text << "  note:        frames.csv was missing or cut and was rebuilt\n";
  Emit(global,
       {{"recording", dir},
        {"source", info.source},
        {"created_utc", info.created_utc},
        {"frames", reader.frame_count()},
        {"width_px", info.width_px},
        {"height_px", info.height_px},
        {"fps", info.fps},
        {"video_codec", info.video_codec},
        {"duration_s", duration_s},
        {"baseline_m", rig.BaselineM()},
        {"height_m", rig.HeightM()},
        {"hfov_deg", rig.left.intrinsics.HfovDeg()},
        {"has_truth", reader.HasTruth()},
        {"index_rebuilt", reader.IndexWasRebuilt()}},
       text.str());
}

}  // namespace

void AddInfoCommand(CLI::App& app, const GlobalOptions& global) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub =
      app.add_subcommand("info", "Describe a stereo recording: frames, size, rig, truth");
  sub->add_option("recording", *dir, "Recording directory")->required();
  sub->callback([dir, &global] { RunInfo(*dir, global); });
}

}  // namespace lookout::cli
