#pragma once

#include "core/io/stereo_frame.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"

#include <array>
#include <string>
#include <vector>

namespace lookout {

// One simulated stereo frame with its ground truth (one line of truth.jsonl).
struct SimulatedFrame {
  StereoFrame frame;
  std::string truth_json;
};

// Per-channel sensor gain (RGB) of one camera of the scenario: the colour mismatch between
// the cameras, drawn from the seed (rig.gain_spread).
Eigen::Vector3f SensorGain(const Scenario& scenario, Side side);

// Renders the frames of a scenario, left and right, and describes what is in them.
class StereoSimulator {
 public:
  explicit StereoSimulator(const Scenario& scenario);

  const SceneModel& scene() const { return scene_; }
  int FrameCount() const { return scene_.scenario().FrameCount(); }
  SimulatedFrame Render(int frame) const;
  // The template of each hull point (rig().hull_points order) per camera (left, right), cut
  // from a view of the calibrated camera on a level ship without vibration or sensor noise, as
  // an average of many frames would be (HullTemplateRect); empty where the point is not seen.
  std::vector<std::array<cv::Mat, 2>> RenderHullTemplates() const;

 private:
  SceneModel scene_;
  ViewRenderer left_, right_;
  Eigen::Vector3f gain_[2];
  mutable RenderScratch scratch_[2];  // Render() is const but not reentrant
};

}  // namespace lookout
