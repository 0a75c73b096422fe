#pragma once

#include "core/alert/alert.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

struct AlertManagerOptions {
  double silence_s = 30.0;  // MSC.302(87): a silenced alert sounds again after this, 1..600
  void Check() const;
};

// One change of an alert's state: what the log records and ALF announces.
struct AlertChange {
  double time_s = 0.0;
  Alert alert;        // as it is after the change
  std::string cause;  // raised, re-sounded, silenced, acknowledged, rectified, normal
};

// Where an acknowledgement or silence comes from.
enum class AlertSource { kThisDisplay, kCentralDisplay };

// The alert state machine of MSC.302(87) for every alert at once, driven by the frames' clock
// only, so a recording replays the same alerts. Alarms and warnings sound while active and
// unacknowledged; cautions are shown while their condition lasts and need no acknowledgement.
class AlertManager {
 public:
  explicit AlertManager(AlertManagerOptions options = {});
  // From the next call on (a silence already running keeps its end).
  void SetOptions(const AlertManagerOptions& options);

  // The conditions true in the frame at `time_s`: new ones are raised, those missing are
  // rectified, silenced alerts whose silence ran out sound again.
  void Update(double time_s, const std::vector<AlertCondition>& active);
  // Acknowledges an active or rectified alert; from a central display (ACN) only category B
  // (category A needs the information shown here). False when nothing changed.
  bool Acknowledge(const AlertKey& key, double time_s,
                   AlertSource from = AlertSource::kThisDisplay);
  // Every alert this display may acknowledge; returns how many changed.
  int AcknowledgeAll(double time_s);
  // Silences a sounding alert for `silence_s`. False when it was not sounding.
  bool Silence(const AlertKey& key, double time_s);
  // Silences every sounding alert; returns how many.
  int SilenceAll(double time_s);

  // Alerts not normal: alarms first, then warnings, cautions; newest first within each.
  std::vector<Alert> Current() const;
  // The highest priority that sounds now, if any.
  std::optional<AlertPriority> Sounding() const;
  // Changes since the last call, oldest first.
  std::vector<AlertChange> TakeChanges();
  // Forgets every alert (a new recording); logs nothing.
  void Reset();

 private:
  void Change(Alert& alert, AlertState state, double time_s, const char* cause);

  AlertManagerOptions options_;
  std::map<AlertKey, Alert> alerts_;  // not normal
  std::vector<AlertChange> changes_;
};

}  // namespace lookout
