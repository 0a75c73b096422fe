#include "live/demo_frames.h"

#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/resources.h"

#include <map>
#include <mutex>

namespace lookout::testing {

const std::pair<std::vector<cv::Mat>, std::vector<cv::Mat>>& DemoFrames(int frame_step) {
  static std::mutex mutex;
  static std::map<int, std::pair<std::vector<cv::Mat>, std::vector<cv::Mat>>> rendered;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = rendered.find(frame_step);
  if (found != rendered.end()) return found->second;
  Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  scenario.rig.camera.width_px = 640;
  scenario.rig.camera.height_px = 360;
  scenario.supersampling = 1;
  const StereoSimulator simulator(scenario);
  auto& out = rendered[frame_step];
  for (int i = 0; i < 4; ++i) {
    const SimulatedFrame f = simulator.Render(i * frame_step);
    out.first.push_back(f.frame.left);
    out.second.push_back(f.frame.right);
  }
  return out;
}

}  // namespace lookout::testing
