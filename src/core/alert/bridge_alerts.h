#pragma once

#include "core/alert/alert_manager.h"
#include "core/alert/target_alerts.h"
#include "core/track/target.h"
#include "core/util/parameters.h"

#include <optional>
#include <vector>

namespace lookout {

// Every alert option: the target limits and the sensor alerts' delays.
struct AlertOptions {
  TargetAlertOptions targets;
  double silence_s = 30.0;       // a silenced alert sounds again after this, 1..600
  double camera_lost_s = 1.0;    // a camera without images this long raises an alarm, 0..60
  double camera_frozen_s = 2.0;  // ... one repeating the same image this long, 0.5..60
  bool horizon_alert = true;     // warning when the sea-sky line stays unfound
  double horizon_lost_s = 10.0;  // ... this long (attitude held, then level), 1..600
  int capacity_caution_at = 90;  // caution when this many target numbers are in use, 1..99
  void Check() const;
};

// Keys, descriptions, units and ranges of AlertOptions ("cpa_limit_m", "silence_s", ...).
const ParameterTable<AlertOptions>& AlertParameters();

// What the sensors did in one frame, for the sensor alerts.
struct SensorStatus {
  bool left_camera = true;   // the frame has a left image
  bool right_camera = true;  // and a right one
  // The camera's image is the same, bit for bit, as in the frame before (FrozenImageWatch).
  bool left_frozen = false;
  bool right_frozen = false;
  // The attitude of this frame was measured (sea-sky line, hull points) or given (an IMU),
  // not held or assumed level.
  bool attitude_measured = true;
};

// What the officer (or a central alert display, by ACN) asks of the alerts.
struct AlertCommand {
  enum class Kind {
    kAcknowledge,
    kAcknowledgeAll,
    kSilence,
    kSilenceAll,
    kSuppressTarget,
    kUnsuppressTarget
  };
  Kind kind = Kind::kAcknowledge;
  AlertKey key;                                  // kAcknowledge, kSilence
  AlertSource from = AlertSource::kThisDisplay;  // kAcknowledge
  int target_id = 0;                             // kSuppressTarget, kUnsuppressTarget
};

// The alerts as a display shows them at one moment: after a frame, or after a command applied
// between frames (so an acknowledgement shows at once while playback is paused).
struct AlertSnapshot {
  double time_s = 0.0;                    // the frame time the alerts are at
  std::vector<Alert> alerts;              // not normal, alarms first (AlertManager::Current)
  std::optional<AlertPriority> sounding;  // what the display sounds now
  std::vector<int> suppressed;            // target numbers whose alerts the officer suppressed
};

// The alert stage of the pipeline: conditions from the targets and the sensors of each frame,
// through the MSC.302(87) state machine. Deterministic on the frames' clock.
class BridgeAlerts {
 public:
  // Returns the alerts not normal after this frame.
  // `ais`: the frame's AIS contacts (FrameResult::ais), for the CPA alarms of AIS stations.
  std::vector<Alert> Update(double time_s, const std::vector<Target>& targets,
                            const SensorStatus& sensors, const AlertOptions& options,
                            const std::vector<AisContact>& ais = {});

  // At the time of the last frame; the next Update() reports the changes. False when it
  // changed nothing (a category A alert acknowledged from a central display, say).
  bool Apply(const AlertCommand& command);
  // Changes since the last call (Update's and Apply's), oldest first.
  std::vector<AlertChange> TakeChanges() { return manager_.TakeChanges(); }
  std::optional<AlertPriority> Sounding() const { return manager_.Sounding(); }
  bool suppressed(int target_id) const { return target_alerts_.suppressed(target_id); }
  // The alerts now, at the time of the last frame, with what Apply() changed since.
  AlertSnapshot Snapshot() const;
  void Reset();

 private:
  AlertManager manager_;
  TargetAlerts target_alerts_;
  double camera_missing_since_s_[2] = {-1.0, -1.0};
  double camera_frozen_since_s_[2] = {-1.0, -1.0};
  double attitude_unmeasured_since_s_ = -1.0;
  double last_time_s_ = 0.0;
};

}  // namespace lookout
