#pragma once

#include <string>

#include "core/io/stereo_frame.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"

namespace lookout {

// One simulated stereo frame with its ground truth (one line of truth.jsonl).
struct SimulatedFrame {
  StereoFrame frame;
  std::string truth_json;
};

// Renders the frames of a scenario, left and right, and describes what is in them.
class StereoSimulator {
 public:
  explicit StereoSimulator(const Scenario& scenario);

  const SceneModel& scene() const { return scene_; }
  int FrameCount() const { return scene_.scenario().FrameCount(); }
  SimulatedFrame Render(int frame) const;

 private:
  SceneModel scene_;
  ViewRenderer left_, right_;
  Eigen::Vector3f gain_[2];
  mutable RenderScratch scratch_[2];  // Render() is const but not reentrant
};

}  // namespace lookout
