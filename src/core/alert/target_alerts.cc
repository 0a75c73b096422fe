#include "core/alert/target_alerts.h"

#include "core/util/check.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace lookout {
namespace {

constexpr double kMetresPerNm = 1852.0;

double CpaOf(const Eigen::Vector4d& s) {
  const Eigen::Vector2d p = s.head<2>(), v = s.tail<2>();
  const double v2 = v.squaredNorm();
  if (v2 < 1e-12) return p.norm();
  const double t = std::max(0.0, -p.dot(v) / v2);
  return (p + t * v).norm();
}

// "Target 3 CPA 0.20 NM in 4.5 min", "AIS BALTIC STAR ...": within ALF's 60 characters.
std::string CpaText(const std::string& who, double cpa_m, double tcpa_s,
                    const std::string& suffix = {}) {
  char text[80];
  std::snprintf(text, sizeof(text), "%s CPA %.2f NM in %.1f min", who.c_str(), cpa_m / kMetresPerNm,
                tcpa_s / 60.0);
  return (text + suffix).substr(0, 60);
}

std::string AisName(const AisContact& c) {
  return c.name.empty() ? std::to_string(c.mmsi) : c.name;
}

// CPA and TCPA inside the limits; once raised (`was`), held until one of them exceeds its limit
// by the clear factor, so a target near a limit does not chatter.
bool CpaInside(double cpa_m, double tcpa_s, bool was, const TargetAlertOptions& o) {
  if (!std::isfinite(cpa_m) || !std::isfinite(tcpa_s) || tcpa_s <= 0.0) return false;
  if (was)
    return cpa_m <= o.cpa_limit_m * o.clear_factor && tcpa_s <= o.tcpa_limit_s * o.clear_factor;
  return cpa_m < o.cpa_limit_m && tcpa_s < o.tcpa_limit_s;
}

// An alarm that was raised stays until its condition has been outside the clear limits for
// clear_after_s (`outside_since_s` keeps when it left them).
template <typename Key>
bool HeldOn(bool inside, bool was, const Key& key, double time_s, const TargetAlertOptions& o,
            std::map<Key, double>* outside_since_s) {
  if (inside || !was) {
    outside_since_s->erase(key);
    return inside;
  }
  const double since = outside_since_s->emplace(key, time_s).first->second;
  if (time_s - since < o.clear_after_s) return true;
  outside_since_s->erase(key);
  return false;
}

// Forgets the holds of alarms no longer standing.
template <typename Key>
void ForgetHolds(const std::set<Key>& standing, std::map<Key, double>* outside_since_s) {
  for (auto it = outside_since_s->begin(); it != outside_since_s->end();) {
    it = standing.count(it->first) ? std::next(it) : outside_since_s->erase(it);
  }
}

AlertCondition CpaAlarm(AlertKind kind, int instance, std::string text) {
  return {{static_cast<int>(kind), instance},
          AlertPriority::kAlarm,
          AlertCategory::kA,
          std::move(text)};
}

}  // namespace

bool CpaTrusted(const Target& t, const TargetAlertOptions& o) {
  return std::isfinite(t.cpa_m) && std::isfinite(t.tcpa_s) &&
         CpaWithSd(t).second <= o.max_cpa_sd_share * o.cpa_limit_m;
}

int AisAlertInstance(uint32_t mmsi) {
  const int six = static_cast<int>(mmsi % 1000000u);
  return six == 0 ? 999999 : six;
}

const ParameterTable<TargetAlertOptions>& TargetAlertParameters() {
  using O = TargetAlertOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Double("cpa_limit_m", "CPA alarm when a target will pass closer than this", "m", 10,
                  10000, [](O& o) -> double& { return o.cpa_limit_m; })
          .Double("tcpa_limit_s", "... and reaches its CPA within this time", "s", 10, 7200,
                  [](O& o) -> double& { return o.tcpa_limit_s; })
          .Double("clear_factor", "A CPA alarm clears once CPA or TCPA exceed the limit x this", "",
                  1, 3, [](O& o) -> double& { return o.clear_factor; })
          .Double("clear_after_s", "... and has stayed so for this long", "s", 0, 60,
                  [](O& o) -> double& { return o.clear_after_s; })
          .Double("max_cpa_sd_share",
                  "No CPA alarm while the CPA's s.d. exceeds this share of "
                  "the limit",
                  "", 0.05, 5, [](O& o) -> double& { return o.max_cpa_sd_share; })
          .Double("max_range_m", "Targets farther raise no alert", "m", 100, 20000,
                  [](O& o) -> double& { return o.max_range_m; })
          .Double("min_speed_kn", "Targets slower over ground raise no CPA alarm (0: all)", "kn", 0,
                  50, [](O& o) -> double& { return o.min_speed_kn; })
          .Bool("lost_target", "Warning when a tracked target is no longer measured",
                [](O& o) -> bool& { return o.lost_target; })
          .Double("lost_min_tracked_s", "... once it was tracked this long", "s", 0, 600,
                  [](O& o) -> double& { return o.lost_min_tracked_s; })
          .Bool("guard_zone", "Warning for a new target inside the guard zone",
                [](O& o) -> bool& { return o.guard_zone; })
          .Double("guard_min_range_m", "Guard zone: inner range", "m", 0, 20000,
                  [](O& o) -> double& { return o.guard_min_range_m; })
          .Double("guard_max_range_m", "Guard zone: outer range", "m", 0, 20000,
                  [](O& o) -> double& { return o.guard_max_range_m; })
          .Double("guard_from_deg", "Guard zone: sector from, clockwise from ahead", "deg", 0, 360,
                  [](O& o) -> double& { return o.guard_from_deg; })
          .Double("guard_to_deg", "Guard zone: sector to, clockwise from ahead", "deg", 0, 360,
                  [](O& o) -> double& { return o.guard_to_deg; });
  return table;
}

void TargetAlertOptions::Check() const {
  CheckParameters(TargetAlertParameters(), *this, "alerts.");
  LOOKOUT_CHECK(guard_min_range_m < guard_max_range_m)
      << "alerts.guard_min_range_m (" << guard_min_range_m
      << " m) must be below alerts.guard_max_range_m (" << guard_max_range_m << " m)";
}

std::pair<double, double> CpaWithSd(const Target& target) {
  Eigen::Vector4d s;
  s << target.xz_m, target.velocity_rel_mps;
  const double cpa = CpaOf(s);
  Eigen::RowVector4d jacobian;
  const double steps[4] = {1.0, 1.0, 0.01, 0.01};  // m, m, m/s, m/s
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d hi = s, lo = s;
    hi[i] += steps[i];
    lo[i] -= steps[i];
    jacobian[i] = (CpaOf(hi) - CpaOf(lo)) / (2.0 * steps[i]);
  }
  const double var = jacobian * target.covariance * jacobian.transpose();
  return {cpa, std::sqrt(std::max(0.0, var))};
}

bool InSector(double bearing_deg, double from_deg, double to_deg) {
  const auto wrap = [](double a) { return std::fmod(std::fmod(a, 360.0) + 360.0, 360.0); };
  const double width = wrap(to_deg - from_deg);
  return width == 0.0 || wrap(bearing_deg - from_deg) <= width;
}

std::vector<AlertCondition> TargetAlerts::Evaluate(double time_s,
                                                   const std::vector<Target>& targets,
                                                   const TargetAlertOptions& o,
                                                   const std::vector<AisContact>& ais) {
  std::vector<AlertCondition> active;
  std::set<Life> alive, cpa_now, guard_now;
  // AIS stations: those no camera target is fused with; those fused with a camera target
  // whose own CPA is not yet trusted (the station's GNSS CPA is known at once); and those
  // whose alarm was raised before (carried, on the camera's CPA once trusted).
  std::set<int> carried;  // camera targets whose ship's alarm is its station's
  std::set<uint32_t> ais_now;
  for (const AisContact& c : ais) {
    if (!c.placed || c.lost || !(c.range_m <= o.max_range_m)) continue;
    const bool was = ais_alarmed_.count(c.mmsi) > 0;
    const auto fused = std::find_if(targets.begin(), targets.end(), [&](const Target& t) {
      return c.fused_target != 0 && t.id == c.fused_target;
    });
    double cpa_m = c.cpa_m, tcpa_s = c.tcpa_s;
    std::string who = "AIS " + AisName(c), suffix;
    if (fused != targets.end()) {
      const Target& t = *fused;
      const bool trusted = CpaTrusted(t, o);
      // The camera target's own alarm stands for the ship, or will once it is due.
      if (!was && (trusted || cpa_alarmed_.count({t.id, t.first_seen_s}) > 0)) continue;
      carried.insert(t.id);
      if (suppressed_.count(t.id) > 0) continue;
      if (trusted) {
        cpa_m = t.cpa_m;
        tcpa_s = t.tcpa_s;
      }
      who = "Target " + std::to_string(t.id);
      suffix = " " + AisName(c);
    }
    const bool on = CpaInside(cpa_m, tcpa_s, was, o) && (was || c.speed_kn >= o.min_speed_kn);
    if (!HeldOn(on, was, c.mmsi, time_s, o, &ais_outside_since_s_)) continue;
    ais_now.insert(c.mmsi);
    active.push_back(CpaAlarm(AlertKind::kAisCpaTcpa, AisAlertInstance(c.mmsi),
                              CpaText(who, cpa_m, tcpa_s, suffix)));
  }
  ForgetHolds(ais_now, &ais_outside_since_s_);
  ais_alarmed_ = std::move(ais_now);

  for (const Target& t : targets) {
    const Life life{t.id, t.first_seen_s};
    alive.insert(life);
    if (t.state == TrackState::kTracking && tracked_since_s_.count(life) == 0) {
      tracked_since_s_[life] = t.time_s;
    }
    if (suppressed_.count(t.id) > 0 || !(t.range_m <= o.max_range_m)) continue;

    // CPA/TCPA: raised on a trusted CPA, held through coasting, cleared with hysteresis. The
    // trust is the CPA's own s.d. from the track's covariance, not the course/speed validity
    // of the display (Target::vector_valid): a boat closing fast on a steady bearing has a
    // well-known CPA seconds before its speed is known to 1 kn, and its alarm is due then.
    const bool was = cpa_alarmed_.count(life) > 0;
    bool cpa = false;
    if (carried.count(t.id) > 0) {
      cpa = false;  // its station's alarm stands for the ship
    } else if (was) {
      cpa = HeldOn(CpaInside(t.cpa_m, t.tcpa_s, true, o), true, life, time_s, o,
                   &cpa_outside_since_s_);
    } else if (t.state == TrackState::kTracking && t.speed_kn >= o.min_speed_kn &&
               CpaInside(t.cpa_m, t.tcpa_s, false, o)) {
      cpa = CpaTrusted(t, o);
    }
    if (cpa) {
      cpa_now.insert(life);
      active.push_back(CpaAlarm(AlertKind::kCpaTcpa, t.id,
                                CpaText("Target " + std::to_string(t.id), t.cpa_m, t.tcpa_s)));
    }

    // Guard zone: a target confirmed inside it is announced once in its life.
    const bool inside = t.range_m >= o.guard_min_range_m && t.range_m <= o.guard_max_range_m &&
                        InSector(t.bearing_deg, o.guard_from_deg, o.guard_to_deg);
    if (o.guard_zone && inside && t.state != TrackState::kAcquiring &&
        (guard_active_.count(life) > 0 || guard_announced_.count(life) == 0)) {
      guard_announced_.insert(life);
      guard_now.insert(life);
      active.push_back({{static_cast<int>(AlertKind::kGuardZone), t.id},
                        AlertPriority::kWarning,
                        AlertCategory::kB,
                        "New target " + std::to_string(t.id) + " in the guard zone"});
    }

    // Lost: a target tracked for a while that the cameras no longer measure.
    const auto since = tracked_since_s_.find(life);
    if (o.lost_target && t.state == TrackState::kLost && since != tracked_since_s_.end() &&
        t.time_s - since->second >= o.lost_min_tracked_s) {
      active.push_back({{static_cast<int>(AlertKind::kLostTarget), t.id},
                        AlertPriority::kWarning,
                        AlertCategory::kB,
                        "Target " + std::to_string(t.id) + " lost"});
    }
  }
  ForgetHolds(cpa_now, &cpa_outside_since_s_);
  cpa_alarmed_ = std::move(cpa_now);
  guard_active_ = std::move(guard_now);
  // Forget the lives that ended (their number may come back as another target).
  for (auto it = tracked_since_s_.begin(); it != tracked_since_s_.end();) {
    it = alive.count(it->first) ? std::next(it) : tracked_since_s_.erase(it);
  }
  for (auto it = guard_announced_.begin(); it != guard_announced_.end();) {
    it = alive.count(*it) ? std::next(it) : guard_announced_.erase(it);
  }
  for (auto it = suppressed_.begin(); it != suppressed_.end();) {
    const bool in_use = std::any_of(alive.begin(), alive.end(),
                                    [&](const Life& life) { return life.first == *it; });
    it = in_use ? std::next(it) : suppressed_.erase(it);
  }
  return active;
}

void TargetAlerts::Suppress(int target_id, bool suppressed) {
  if (suppressed) {
    suppressed_.insert(target_id);
  } else {
    suppressed_.erase(target_id);
  }
}

void TargetAlerts::Reset() {
  cpa_alarmed_.clear();
  ais_alarmed_.clear();
  cpa_outside_since_s_.clear();
  ais_outside_since_s_.clear();
  guard_announced_.clear();
  guard_active_.clear();
  tracked_since_s_.clear();
  suppressed_.clear();
}

}  // namespace lookout
