#pragma once

#include <string>

namespace lookout {

// Bridge alert management (IMO MSC.302(87), IEC 62923-1). An alarm calls for immediate
// attention and action, a warning for attention, a caution for awareness only.
enum class AlertPriority { kAlarm, kWarning, kCaution };
// Category A: acknowledged only where the information to decide is shown (this display);
// category B: may also be acknowledged from a central alert display (ACN).
enum class AlertCategory { kA, kB };
// The states of MSC.302(87): active and unacknowledged (sounding), silenced (sounds again after
// the silence time unless acknowledged), acknowledged; rectified but not yet acknowledged;
// normal (gone).
enum class AlertState {
  kNormal,
  kActiveUnacknowledged,
  kActiveSilenced,
  kActiveAcknowledged,
  kRectifiedUnacknowledged,
};

const char* AlertPriorityName(AlertPriority priority);  // "alarm", "warning", "caution"
const char* AlertStateName(AlertState state);           // "active-unacknowledged", ...

// What raises an alert; the instance tells two of a kind apart (the target number).
struct AlertKey {
  int identifier = 0;  // AlertKind value, the ALF alert identifier
  int instance = 0;    // target number, camera, ...; 0 when there is one of a kind
  bool operator<(const AlertKey& o) const {
    return identifier != o.identifier ? identifier < o.identifier : instance < o.instance;
  }
  bool operator==(const AlertKey& o) const {
    return identifier == o.identifier && instance == o.instance;
  }
};

// The alerts Lookout raises. Values are ALF alert identifiers from the range IEC 61162-1 keeps
// for proprietary alerts (10000 and up), sent with the manufacturer mnemonic.
enum class AlertKind {
  kCpaTcpa = 10001,        // a target will pass closer than the CPA limit, soon
  kGuardZone = 10002,      // a new target in the guard zone
  kLostTarget = 10003,     // a tracked target is no longer measured
  kAisCpaTcpa = 10004,     // as kCpaTcpa for an AIS station; instance AisAlertInstance(mmsi)
  kCameraLost = 10011,     // a camera delivers no images
  kHorizonLost = 10012,    // the sea-sky line is not found: attitude held or level
  kTrackCapacity = 10013,  // target numbers nearly all in use
  kCameraFrozen = 10014,   // a camera repeats the same image while time goes on
};

// A condition as a condition evaluator sees it in one frame: true while it lasts.
struct AlertCondition {
  AlertKey key;
  AlertPriority priority = AlertPriority::kWarning;
  AlertCategory category = AlertCategory::kB;
  std::string text;  // for the officer, up to 60 characters (one ALF sentence's share)
};

// An alert as the displays show it.
struct Alert {
  AlertKey key;
  AlertPriority priority = AlertPriority::kWarning;
  AlertCategory category = AlertCategory::kB;
  AlertState state = AlertState::kNormal;
  std::string text;
  double raised_s = 0.0;          // frame time the condition last became true
  double changed_s = 0.0;         // frame time of the last change of state
  double silenced_until_s = 0.0;  // while silenced
  int revision = 1;               // ALF revision counter, 1..99, up at every change
};

}  // namespace lookout
