#pragma once

#include "core/alert/bridge_alerts.h"
#include "core/io/stereo_frame.h"
#include "core/pipeline/frame_result.h"

#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include <Eigen/Core>

namespace lookout {

class StereoRectification;
struct PipelineOptions;

// The processing a worker thread runs on each frame: the Pipeline for a recording or camera
// pair, a stand-in in tests. The worker owns it and calls it from its thread only; commands
// from the display are applied between frames (GUIDE §3).
class FrameAnalyzer {
 public:
  virtual ~FrameAnalyzer() = default;

  // Everything the display draws for one frame. Throws lookout::Error on bad input.
  virtual FrameResult Analyze(const StereoFrame& frame) = 0;
  // Frames stop being consecutive (seek, step back, loop): forget state across frames.
  virtual void Reset() {}
  // Manual acquisition at a pixel of the last processed left image (ch. 3.4); returns the new
  // target's number, or 0 when nothing there can be followed.
  virtual int AcquireManualTarget(const Eigen::Vector2d& left_px) {
    (void)left_px;
    return 0;
  }
  virtual void CancelTarget(int id) { (void)id; }
  virtual void CancelAllTargets() {}
  // Acknowledge, silence or suppress alerts; false when nothing changed.
  virtual bool ApplyAlertCommand(const AlertCommand& command) {
    (void)command;
    return false;
  }
  // The alerts now, after the commands applied since the last frame; nullopt when this
  // analyzer raises none (a stand-in).
  virtual std::optional<AlertSnapshot> CurrentAlerts() const { return std::nullopt; }
  // The rectification FrameResult's salient points and matches refer to; null when none.
  virtual const StereoRectification* rectification() const { return nullptr; }

  // Thread-safe (any thread, never waits on a frame): the options the next Analyze() uses,
  // swapped whole and never edited in place (GUIDE §3). Null is ignored.
  void SetOptions(std::shared_ptr<const PipelineOptions> options) {
    if (!options) return;
    std::lock_guard<std::mutex> lock(options_mutex_);
    options_ = std::move(options);
  }
  // The options last set, null when none were; Analyze() reads them once per frame.
  std::shared_ptr<const PipelineOptions> options() const {
    std::lock_guard<std::mutex> lock(options_mutex_);
    return options_;
  }

 private:
  mutable std::mutex options_mutex_;  // held only to copy the pointer
  std::shared_ptr<const PipelineOptions> options_;
};

}  // namespace lookout
