#pragma once

#include "core/alert/alert_manager.h"
#include "core/alert/target_alerts.h"
#include "core/eval/track_association.h"
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"

#include <string>
#include <vector>

namespace lookout {

// How the CPA/TCPA alarms of a run are scored against the truth (issue 19's measurement).
struct AlarmEvaluationOptions {
  TargetAlertOptions limits;  // the CPA and TCPA limits the run used
  // A true target whose CPA never comes within this many times the limit (while its TCPA is
  // within as many times its limit) should raise no alarm: an alarm on it is false.
  double false_factor = 1.3;  // 1..10
  // The alarm is due this long after the later of the true condition and the confirmation of
  // a track on the target; a target whose condition holds at least this long after that with
  // no alarm is missed.
  double due_s = 5.0;  // 0..600
};

struct TargetAlarm {
  std::string name;
  bool condition = false;    // the true CPA and TCPA were inside the limits in some frame
  bool near = false;         // within false_factor of them: an alarm is not false
  double condition_s = 0.0;  // first frame of the true condition; NaN: never
  double confirmed_s = 0.0;  // first frame a track on it was in state tracking; NaN: never
  double alarm_s = 0.0;      // first CPA alarm raised on a track on it; NaN: none
  double delay_s = 0.0;      // alarm_s - max(condition_s, confirmed_s); NaN without both
  bool missed = false;       // due, and no alarm while its condition held plus due_s
};

struct AlarmEvaluation {
  std::vector<TargetAlarm> targets;            // in the truth's order
  int alarms = 0;                              // CPA alarms raised
  int false_alarms = 0;                        // on targets that were never near, or on no target
  std::vector<std::string> false_alarm_texts;  // "12.3 s: Target 4 ... (on fishing boat)"
  int missed = 0;
  double median_delay_s = 0.0;  // over the targets with a delay; NaN without
  double worst_delay_s = 0.0;
  double hours = 0.0;  // of the run
  double false_per_hour = 0.0;
};

// Scores the CPA alarms among `changes` (an alerts.csv) of a run whose tracks are `rows`,
// matched to the truth as `association` says: an alarm belongs to the truth target its track
// (the row of its number at the alarm's frame) lies on; an AIS station's alarm to the truth
// target sending its MMSI.
AlarmEvaluation EvaluateAlarms(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const TrackAssociation& association,
                               const std::vector<AlertChange>& changes,
                               const AlarmEvaluationOptions& options);

}  // namespace lookout
