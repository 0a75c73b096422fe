#include "core/sim/simulate.h"

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/nav_stream.h"
#include "core/util/check.h"

#include <algorithm>
#include <filesystem>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

namespace lookout {

void WriteHullTemplates(const StereoSimulator& simulator, const std::string& dir) {
  const std::vector<HullPoint>& points = simulator.scene().rig().hull_points;
  if (points.empty()) return;
  const std::vector<std::array<cv::Mat, 2>> templates = simulator.RenderHullTemplates();
  for (size_t k = 0; k < points.size(); ++k) {
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HullPoint::View& view = side == Side::kLeft ? points[k].left : points[k].right;
      if (!view.seen) continue;
      const std::string path = (std::filesystem::path(dir) / view.template_file).string();
      bool written = false;
      try {
        written = cv::imwrite(path, templates[k][static_cast<int>(side)]);
      } catch (const cv::Exception& e) {
        throw Error(path + ": cannot write the hull point template: " + e.what());
      }
      if (!written) throw Error(path + ": cannot write the hull point template");
    }
  }
}

int64_t SimulateRecording(const Scenario& scenario, const std::string& out_dir,
                          const SimulateOptions& options, const SimulateProgress& progress) {
  if (options.threads > 0) cv::setNumThreads(options.threads);
  const StereoSimulator simulator(scenario);
  int64_t total = simulator.FrameCount();
  if (options.max_frames >= 0) total = std::min<int64_t>(total, options.max_frames);

  RecordingInfo info;
  info.source = "sim:" + scenario.source_file;
  info.fps = scenario.fps;
  info.width_px = scenario.rig.camera.width_px;
  info.height_px = scenario.rig.camera.height_px;
  RecordingWriter writer(out_dir, info, RigToYaml(simulator.scene().rig()));
  writer.WriteScenario(scenario.yaml_text);
  WriteHullTemplates(simulator, out_dir);
  // The navigation stream in step with the frames: before each frame, what was received
  // since the last one; after the last, up to the next frame's time.
  double nav_until_s = 0.0;
  const auto append_nav = [&](double until_s) {
    for (const TimedSentence& s : SimulateNavSentences(simulator.scene(), nav_until_s, until_s)) {
      writer.AppendNav(s.time_s, s.sentence);
    }
    nav_until_s = until_s;
  };
  for (int64_t i = 0; i < total; ++i) {
    const SimulatedFrame frame = simulator.Render(static_cast<int>(i));
    append_nav(std::max(nav_until_s, std::min(frame.frame.left_time_s, frame.frame.right_time_s)));
    writer.Write(frame.frame);
    writer.AppendTruth(frame.truth_json);
    if (progress && !progress(i + 1, total)) break;
  }
  append_nav(static_cast<double>(writer.frames_written()) / scenario.fps);
  writer.Close();
  return writer.frames_written();
}

}  // namespace lookout
