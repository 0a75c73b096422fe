#pragma once

#include "core/alert/alert.h"
#include "core/fusion/ais_contact.h"
#include "core/track/target.h"
#include "core/util/parameters.h"

#include <map>
#include <set>
#include <utility>
#include <vector>

namespace lookout {

// Limits of the target alerts (ARPA, IMO MSC.192(79)). Defaults fit a camera's range: radar
// sets use 0.5-2 NM and 12-30 min, which would alarm on every ship the cameras can see.
struct TargetAlertOptions {
  double cpa_limit_m = 463.0;   // 0.25 NM: alarm when the CPA is closer, 10..10000
  double tcpa_limit_s = 360.0;  // and reached within this (6 min), 10..7200
  // Hysteresis: an alarm is rectified only once CPA or TCPA exceeds its limit by this factor,
  // so a target near a limit does not chatter. 1..3
  double clear_factor = 1.2;
  // ... and has stayed so for this long: an early vector's TCPA swings across the limit from
  // frame to frame, and each swing would otherwise raise the alarm anew. 0..60
  double clear_after_s = 3.0;
  // The CPA must be known to better than this share of the limit (its s.d. from the track's
  // covariance): a vector still being learnt gives no alarm, a wrong one being worse. 0.05..5
  double max_cpa_sd_share = 0.5;
  double max_range_m = 4000.0;  // targets farther raise nothing, 100..20000
  double min_speed_kn = 0.0;    // targets slower over ground raise no CPA alarm (0: all), 0..50
  bool lost_target = true;      // warning when a tracked target is no longer measured
  double lost_min_tracked_s = 10.0;  // ... after it was tracked this long, 0..600
  bool guard_zone = false;           // warning for a new target inside the guard zone
  double guard_min_range_m = 0.0;    // the zone's range band, 0..20000
  double guard_max_range_m = 1000.0;
  double guard_from_deg = 270.0;  // and its sector, clockwise from ahead, from .. to
  double guard_to_deg = 90.0;
  void Check() const;
};

// Keys, descriptions, units and ranges of TargetAlertOptions.
const ParameterTable<TargetAlertOptions>& TargetAlertParameters();

// The CPA and its standard deviation from the track's relative position, velocity and their
// covariance (first-order propagation, the Jacobian by central differences).
std::pair<double, double> CpaWithSd(const Target& target);

// The target's CPA is known well enough to alarm on: finite, its s.d. within
// max_cpa_sd_share of the limit.
bool CpaTrusted(const Target& target, const TargetAlertOptions& options);

// True when the bearing (clockwise from ahead) lies in the sector from `from_deg` clockwise to
// `to_deg`.
bool InSector(double bearing_deg, double from_deg, double to_deg);

// The ALF alert instance of an AIS station's CPA alarm: IEC 61162-1 allows 1..999999, so the
// MMSI's last six digits (the MID's three go; two stations in one picture that share the other
// six are not expected). The alert's text names the station.
int AisAlertInstance(uint32_t mmsi);

// Target conditions of one frame: CPA/TCPA alarm, new target in the guard zone, lost target.
// Holds the hysteresis and which targets were already announced; suppressed targets raise
// nothing (the officer decided so, and the display shows it).
//
// CPA alarms are raised for camera targets (fused or not) and for AIS stations no camera
// target is fused with (outside the view, beyond camera range): one alarm per ship. A fused
// ship whose camera CPA is not yet trusted alarms on its station's CPA, under the station's
// key; a station that alarmed (before the fusion, or so) keeps its alarm, judged on the
// camera target's CPA once that is trusted, so the fusion neither silences it nor raises it a
// second time.
class TargetAlerts {
 public:
  std::vector<AlertCondition> Evaluate(double time_s, const std::vector<Target>& targets,
                                       const TargetAlertOptions& options,
                                       const std::vector<AisContact>& ais = {});
  void Suppress(int target_id, bool suppressed);
  bool suppressed(int target_id) const { return suppressed_.count(target_id) > 0; }
  // Every number suppressed (numbers no longer in use are forgotten at the next Evaluate).
  const std::set<int>& suppressed_targets() const { return suppressed_; }
  void Reset();

 private:
  using Life = std::pair<int, double>;  // number and first_seen_s: one target's life
  std::set<Life> cpa_alarmed_;
  std::set<uint32_t> ais_alarmed_;  // MMSIs
  // Alarms held while their condition is outside the clear limits: since when.
  std::map<Life, double> cpa_outside_since_s_;
  std::map<uint32_t, double> ais_outside_since_s_;
  std::set<Life> guard_announced_;  // raised once per life
  std::set<Life> guard_active_;
  std::map<Life, double> tracked_since_s_;
  std::set<int> suppressed_;
};

}  // namespace lookout
