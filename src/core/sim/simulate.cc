#include "core/sim/simulate.h"

#include <algorithm>

#include <opencv2/core/utility.hpp>

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/frame_renderer.h"

namespace lookout {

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
  for (int64_t i = 0; i < total; ++i) {
    const SimulatedFrame frame = simulator.Render(static_cast<int>(i));
    writer.Write(frame.frame);
    writer.AppendTruth(frame.truth_json);
    if (progress && !progress(i + 1, total)) break;
  }
  writer.Close();
  return writer.frames_written();
}

}  // namespace lookout
