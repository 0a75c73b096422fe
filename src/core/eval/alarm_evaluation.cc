#include "core/eval/alarm_evaluation.h"

#include "core/alert/alert.h"
#include "core/geometry/rotation.h"
#include "core/track/encounter.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace lookout {
namespace {

// The true encounter of a target: its motion over ground less own ship's.
Encounter TrueEncounter(const TruthFrame& frame, const TruthTarget& t) {
  const double c = DegToRad(t.course_deg);
  const Eigen::Vector2d velocity =
      t.speed_kn * kKnotMps * Eigen::Vector2d(std::sin(c), std::cos(c));
  return ComputeEncounter(Eigen::Vector2d(t.position_m.x(), t.position_m.z()),
                          velocity - frame.OwnVelocityMps());
}

bool Inside(const Encounter& e, double cpa_m, double tcpa_s) {
  return e.cpa_m < cpa_m && e.tcpa_s > 0.0 && e.tcpa_s < tcpa_s;
}

// Index of the truth frame at or just before `time_s`.
size_t FrameAt(const std::vector<TruthFrame>& truth, double time_s) {
  const auto it = std::upper_bound(truth.begin(), truth.end(), time_s,
                                   [](double t, const TruthFrame& f) { return t < f.time_s; });
  return it == truth.begin() ? 0 : static_cast<size_t>(it - truth.begin()) - 1;
}

}  // namespace

AlarmEvaluation EvaluateAlarms(const std::vector<TruthFrame>& truth,
                               const std::vector<TrackRow>& rows,
                               const TrackAssociation& association,
                               const std::vector<AlertChange>& changes,
                               const AlarmEvaluationOptions& options) {
  AlarmEvaluation out;
  if (truth.empty()) return out;
  const TargetAlertOptions& l = options.limits;
  const size_t n = truth.front().targets.size();
  out.targets.resize(n);
  std::vector<double> condition_end_s(n, NAN);
  for (size_t i = 0; i < n; ++i) {
    TargetAlarm& a = out.targets[i];
    a.name = truth.front().targets[i].name;
    a.condition_s = a.confirmed_s = a.alarm_s = a.delay_s = NAN;
  }
  for (const TruthFrame& frame : truth) {
    for (size_t i = 0; i < n && i < frame.targets.size(); ++i) {
      const Encounter e = TrueEncounter(frame, frame.targets[i]);
      TargetAlarm& a = out.targets[i];
      if (Inside(e, l.cpa_limit_m, l.tcpa_limit_s)) {
        if (!a.condition) a.condition_s = frame.time_s;
        a.condition = true;
        condition_end_s[i] = frame.time_s;
      }
      a.near |=
          Inside(e, options.false_factor * l.cpa_limit_m, options.false_factor * l.tcpa_limit_s);
    }
  }
  // The truth target of each row, by frame and number, and the first confirmed one per target.
  std::map<std::pair<int64_t, int>, int> truth_of;  // (frame, id) -> truth target or -1
  for (size_t r = 0; r < rows.size(); ++r) {
    const Track& track = association.tracks[association.row_track[r]];
    truth_of[{rows[r].frame, rows[r].id}] = track.truth_target;
    if (rows[r].state == "tracking" && track.truth_target >= 0 &&
        static_cast<size_t>(track.truth_target) < n) {
      TargetAlarm& a = out.targets[track.truth_target];
      if (std::isnan(a.confirmed_s) || rows[r].time_s < a.confirmed_s)
        a.confirmed_s = rows[r].time_s;
    }
  }
  // An AIS station's alarm belongs to the truth target that sends its MMSI.
  std::map<int, int> truth_of_station;  // AisAlertInstance -> truth target
  for (size_t i = 0; i < n; ++i) {
    const auto& mmsi = truth.front().targets[i].mmsi;
    if (mmsi) truth_of_station[AisAlertInstance(*mmsi)] = static_cast<int>(i);
  }
  for (const AlertChange& c : changes) {
    const bool camera = c.alert.key.identifier == static_cast<int>(AlertKind::kCpaTcpa);
    const bool station = c.alert.key.identifier == static_cast<int>(AlertKind::kAisCpaTcpa);
    if (c.cause != "raised" || !(camera || station)) continue;
    ++out.alarms;
    const int64_t frame = truth[FrameAt(truth, c.time_s)].frame;
    int target = -1;
    if (camera) {
      const auto it = truth_of.find({frame, c.alert.key.instance});
      if (it != truth_of.end()) target = it->second;
    } else if (const auto it = truth_of_station.find(c.alert.key.instance);
               it != truth_of_station.end()) {
      target = it->second;
    }
    const bool on_target = target >= 0 && static_cast<size_t>(target) < n;
    if (on_target && std::isnan(out.targets[target].alarm_s))
      out.targets[target].alarm_s = c.time_s;
    if (!on_target || !out.targets[target].near) {
      ++out.false_alarms;
      std::ostringstream text;
      text.setf(std::ios::fixed);
      text.precision(1);
      text << c.time_s << " s: " << c.alert.text << " ("
           << (on_target ? "on " + out.targets[target].name + ", never near" : "on no target")
           << ")";
      out.false_alarm_texts.push_back(text.str());
    }
  }
  std::vector<double> delays;
  for (size_t i = 0; i < n; ++i) {
    TargetAlarm& a = out.targets[i];
    if (!a.condition || std::isnan(a.confirmed_s)) continue;
    const double due_from = std::max(a.condition_s, a.confirmed_s);
    if (!std::isnan(a.alarm_s)) {
      a.delay_s = a.alarm_s - due_from;
      delays.push_back(a.delay_s);
    } else if (condition_end_s[i] >= due_from && truth.back().time_s >= due_from + options.due_s) {
      a.missed = true;
      ++out.missed;
    }
  }
  out.median_delay_s = out.worst_delay_s = NAN;
  if (!delays.empty()) {
    std::sort(delays.begin(), delays.end());
    const size_t m = delays.size();
    out.median_delay_s = m % 2 ? delays[m / 2] : 0.5 * (delays[m / 2 - 1] + delays[m / 2]);
    out.worst_delay_s = delays.back();
  }
  out.hours = (truth.back().time_s - truth.front().time_s) / 3600.0;
  out.false_per_hour = out.hours > 0.0 ? out.false_alarms / out.hours : 0.0;
  return out;
}

}  // namespace lookout
