#pragma once

#include "core/alert/bridge_alerts.h"
#include "core/fusion/fusion_options.h"
#include "core/horizon/ship_motion.h"
#include "core/pipeline/measurement.h"
#include "core/pipeline/own_ship_input.h"
#include "core/track/tracker.h"

#include <memory>
#include <optional>

#include <Eigen/Core>

namespace lookout {

// Every option of the processing chain: own-ship motion (ch. 7), measurement (ch. 3-5, 8)
// and tracking (ch. 6).
struct PipelineOptions {
  MotionOptions motion;
  MeasurementOptions measurement;
  TrackerOptions tracking;
  AlertOptions alerts;
  FusionOptions fusion;
  void Check() const;
};

// The whole chain for one rig: measurement, then tracking; FrameResult carries everything the
// displays draw. Not thread-safe: one instance per worker thread; commands such as manual
// acquisition are applied between frames by the thread that owns it.
class Pipeline {
 public:
  // `hull`: the tracker of the rig's hull points (ch. 7.2.2), or null without them.
  explicit Pipeline(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull = nullptr);
  ~Pipeline();

  // A frame with one image empty (a live camera lost) is not measured: the targets coast.
  FrameResult ProcessFrame(const StereoFrame& frame, const OwnShipInput& own_ship,
                           const PipelineOptions& options);

  // The rectification FrameResult's salient points and matches refer to.
  const StereoRectification& rectification() const;

  // Manual acquisition (ch. 3.4): follow the point at `left_px` (original left image of the
  // last processed frame), or the nearest one within a few pixels that has texture and
  // matches, by template search; returns the new target's number (a tracked target's own
  // when the pick is on it), or 0 when nothing there can be followed or no number is free.
  int AcquireManualTarget(const Eigen::Vector2d& left_px);
  void CancelTarget(int id);
  void CancelAllTargets();
  // Acknowledge, silence, suppress (at the time of the last frame); the next FrameResult shows
  // the effect. A suppressed target raises no alert until it is dropped (the display marks it).
  bool ApplyAlertCommand(const AlertCommand& command);
  // The alerts at the last frame's time with the commands applied since: what the display
  // shows after a command without waiting for the next frame (playback paused).
  AlertSnapshot CurrentAlerts() const;
  void Reset();

 private:
  FrameResult CoastFrame(const StereoFrame& frame, const OwnShipInput& own_ship,
                         const PipelineOptions& options);
  void Track(const std::vector<ManualMeasurement>& manual, const OwnShipInput& own_ship,
             const PipelineOptions& options, FrameResult* result);
  void Fuse(const OwnShipInput& own_ship, const PipelineOptions& options, FrameResult* result);
  void RaiseAlerts(const StereoFrame& frame, const PipelineOptions& options, FrameResult* result);
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace lookout
