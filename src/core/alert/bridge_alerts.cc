#include "core/alert/bridge_alerts.h"

#include "core/util/check.h"

#include <set>
#include <string>

namespace lookout {
namespace {

// Seconds a condition has lasted, `since_s` kept at the frame it began (-1: not present).
double Lasting(bool present, double time_s, double* since_s) {
  if (!present) {
    *since_s = -1.0;
    return -1.0;
  }
  if (*since_s < 0.0) *since_s = time_s;
  return time_s - *since_s;
}

}  // namespace

const ParameterTable<AlertOptions>& AlertParameters() {
  using O = AlertOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Nest("", TargetAlertParameters(), [](O& o) -> TargetAlertOptions& { return o.targets; })
          .Double("silence_s", "A silenced alert sounds again after this (MSC.302(87): 30 s)", "s",
                  1, 600, [](O& o) -> double& { return o.silence_s; })
          .Double("camera_lost_s", "Alarm when a camera delivers no images for this long", "s", 0,
                  60, [](O& o) -> double& { return o.camera_lost_s; })
          .Double("camera_frozen_s",
                  "Alarm when a camera repeats the same image for this long (a hung encoder)", "s",
                  0.5, 60, [](O& o) -> double& { return o.camera_frozen_s; })
          .Bool("horizon_alert", "Warning when the sea-sky line stays unfound",
                [](O& o) -> bool& { return o.horizon_alert; })
          .Double("horizon_lost_s", "... for this long (attitude held, then level)", "s", 1, 600,
                  [](O& o) -> double& { return o.horizon_lost_s; })
          .Int("capacity_caution_at", "Caution when this many target numbers are in use", "", 1, 99,
               [](O& o) -> int& { return o.capacity_caution_at; });
  return table;
}

void AlertOptions::Check() const {
  targets.Check();
  CheckParameters(AlertParameters(), *this, "alerts.");
}

std::vector<Alert> BridgeAlerts::Update(double time_s, const std::vector<Target>& targets,
                                        const SensorStatus& sensors, const AlertOptions& options,
                                        const std::vector<AisContact>& ais) {
  last_time_s_ = time_s;
  manager_.SetOptions({options.silence_s});
  std::vector<AlertCondition> active =
      target_alerts_.Evaluate(time_s, targets, options.targets, ais);

  const bool seen[2] = {sensors.left_camera, sensors.right_camera};
  const char* names[2] = {"left", "right"};
  for (int c = 0; c < 2; ++c) {
    if (Lasting(!seen[c], time_s, &camera_missing_since_s_[c]) >= options.camera_lost_s) {
      active.push_back({{static_cast<int>(AlertKind::kCameraLost), c + 1},
                        AlertPriority::kAlarm,
                        AlertCategory::kB,
                        std::string("The ") + names[c] + " camera delivers no images"});
    }
    const bool frozen = c == 0 ? sensors.left_frozen : sensors.right_frozen;
    if (Lasting(frozen, time_s, &camera_frozen_since_s_[c]) >= options.camera_frozen_s) {
      active.push_back({{static_cast<int>(AlertKind::kCameraFrozen), c + 1},
                        AlertPriority::kAlarm,
                        AlertCategory::kB,
                        std::string("The ") + names[c] + " camera image is frozen"});
    }
  }
  // Without both images the attitude is not measured either: the camera alert says why.
  const bool unmeasured = !sensors.attitude_measured && seen[0] && seen[1];
  if (options.horizon_alert &&
      Lasting(unmeasured, time_s, &attitude_unmeasured_since_s_) >= options.horizon_lost_s) {
    active.push_back({{static_cast<int>(AlertKind::kHorizonLost), 0},
                      AlertPriority::kWarning,
                      AlertCategory::kB,
                      "Sea-sky line not found: roll and pitch not measured"});
  }
  if (static_cast<int>(targets.size()) >= options.capacity_caution_at) {
    active.push_back({{static_cast<int>(AlertKind::kTrackCapacity), 0},
                      AlertPriority::kCaution,
                      AlertCategory::kB,
                      std::to_string(targets.size()) + " of 99 target numbers in use"});
  }
  manager_.Update(time_s, active);
  return manager_.Current();
}

bool BridgeAlerts::Apply(const AlertCommand& c) {
  using Kind = AlertCommand::Kind;
  switch (c.kind) {
    case Kind::kAcknowledge:
      return manager_.Acknowledge(c.key, last_time_s_, c.from);
    case Kind::kAcknowledgeAll:
      return manager_.AcknowledgeAll(last_time_s_) > 0;
    case Kind::kSilence:
      return manager_.Silence(c.key, last_time_s_);
    case Kind::kSilenceAll:
      return manager_.SilenceAll(last_time_s_) > 0;
    case Kind::kSuppressTarget:
    case Kind::kUnsuppressTarget:
      target_alerts_.Suppress(c.target_id, c.kind == Kind::kSuppressTarget);
      return true;
  }
  return false;
}

AlertSnapshot BridgeAlerts::Snapshot() const {
  AlertSnapshot snapshot;
  snapshot.time_s = last_time_s_;
  snapshot.alerts = manager_.Current();
  snapshot.sounding = manager_.Sounding();
  const std::set<int>& suppressed = target_alerts_.suppressed_targets();
  snapshot.suppressed.assign(suppressed.begin(), suppressed.end());
  return snapshot;
}

void BridgeAlerts::Reset() {
  manager_.Reset();
  target_alerts_.Reset();
  camera_missing_since_s_[0] = camera_missing_since_s_[1] = -1.0;
  camera_frozen_since_s_[0] = camera_frozen_since_s_[1] = -1.0;
  attitude_unmeasured_since_s_ = -1.0;
}

}  // namespace lookout
