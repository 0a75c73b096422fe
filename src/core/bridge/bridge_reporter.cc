#include "core/bridge/bridge_reporter.h"

#include "core/nav/geodesy.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace lookout {
namespace {

constexpr double kMetresPerNm = 1852.0;

double Wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

std::optional<double> Finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string TargetName(int id) {
  char name[8];
  std::snprintf(name, sizeof(name), "CAM%02d", id);
  return name;
}

}  // namespace

void BridgeReportOptions::Check() const {
  LOOKOUT_CHECK(target_interval_s >= 0.1 && target_interval_s <= 60.0)
      << "bridge.target_interval_s: " << target_interval_s << " is outside 0.1..60 s";
  LOOKOUT_CHECK(alert_list_interval_s >= 1.0 && alert_list_interval_s <= 600.0)
      << "bridge.alert_list_interval_s: " << alert_list_interval_s << " is outside 1..600 s";
  LOOKOUT_CHECK(heartbeat_interval_s >= 1.0 && heartbeat_interval_s <= 600.0)
      << "bridge.heartbeat_interval_s: " << heartbeat_interval_s << " is outside 1..600 s";
  TargetSentenceOptions{talker}.Check();
}

std::string BridgeTargetName(int id, const TargetIdentity* identity) {
  if (identity == nullptr || identity->source != TargetSource::kFused) return TargetName(id);
  return identity->name.empty() ? std::to_string(identity->mmsi) : identity->name;
}

TtmData TargetTtm(const Target& t, const OwnShipFix& own, bool vector_valid,
                  const std::string& name) {
  TtmData m;
  m.number = t.id;
  m.distance_nm = t.range_m / kMetresPerNm;
  const bool north = own.heading_deg.has_value();
  const double heading = own.heading_deg.value_or(0.0);
  m.bearing_deg = Wrap360(t.bearing_deg + heading);
  m.bearing_true = north;
  if (vector_valid) {
    m.speed_kn = Finite(t.speed_kn);
    if (const auto course = Finite(t.course_deg)) m.course_deg = Wrap360(*course + heading);
    m.course_true = north;
    if (const auto cpa = Finite(t.cpa_m)) m.cpa_nm = *cpa / kMetresPerNm;
    if (const auto tcpa = Finite(t.tcpa_s)) m.tcpa_min = *tcpa / 60.0;
  }
  m.name = name.empty() ? TargetName(t.id) : name;
  m.status = vector_valid ? TargetStatus::kTracking : TargetStatus::kQuery;
  if (own.utc_s) m.utc = UtcTimeFromSecondsOfDay(*own.utc_s);
  m.acquisition = t.origin == TargetOrigin::kManual ? TargetAcquisition::kManual
                                                    : TargetAcquisition::kAutomatic;
  return m;
}

BridgeReporter::BridgeReporter(BridgeReportOptions options) : options_(std::move(options)) {
  options_.Check();
}

std::vector<std::string> BridgeReporter::Update(double time_s, const std::vector<Target>& targets,
                                                const std::vector<AlertChange>& alert_changes,
                                                const std::vector<Alert>& alerts,
                                                const OwnShipFix& own,
                                                const std::vector<TargetIdentity>& identities) {
  std::vector<std::string> out;
  const TargetSentenceOptions sentences{options_.talker};
  std::set<int> alive;
  for (const Target& t : targets) {
    if (t.id < 1 || t.id > 99 || !std::isfinite(t.range_m)) continue;
    alive.insert(t.id);
    const auto last = last_sent_s_.find(t.id);
    if (last != last_sent_s_.end() && time_s - last->second < options_.target_interval_s - 1e-6)
      continue;
    try {
      // The tracker's one rule (track/ VectorValid); never while acquiring.
      const bool valid = t.vector_valid && t.state != TrackState::kAcquiring;
      const auto identity =
          std::find_if(identities.begin(), identities.end(),
                       [&](const TargetIdentity& i) { return i.target_id == t.id; });
      const std::string name =
          BridgeTargetName(t.id, identity == identities.end() ? nullptr : &*identity);
      const TtmData ttm = TargetTtm(t, own, valid, name);
      out.push_back(EncodeTtm(ttm, sentences));
      last_sent_s_[t.id] = time_s;
      last_name_[t.id] = name;
      if (options_.tll && own.position && own.heading_deg) {
        // World frame to the globe: by range and true bearing from own position (geodesy).
        TllData tll;
        tll.number = t.id;
        tll.position = LatLonFromWorld(*own.position, *own.heading_deg, t.xz_m);
        tll.name = ttm.name;
        tll.utc = ttm.utc;
        tll.status = ttm.status;
        out.push_back(EncodeTll(tll, sentences));
      }
    } catch (const Error&) {
      // Beyond what TTM carries (999 NM, 999 kn): not a target a camera measures; skipped.
    }
  }
  for (auto it = last_sent_s_.begin(); it != last_sent_s_.end();) {
    if (alive.count(it->first)) {
      ++it;
      continue;
    }
    std::optional<UtcTime> utc;
    if (own.utc_s) utc = UtcTimeFromSecondsOfDay(*own.utc_s);
    const auto name = last_name_.find(it->first);
    out.push_back(EncodeTtm(
        DroppedTargetTtm(it->first, name != last_name_.end() ? name->second : TargetName(it->first),
                         utc),
        sentences));
    if (name != last_name_.end()) last_name_.erase(name);
    it = last_sent_s_.erase(it);
  }
  if (!options_.alerts) return out;
  const AlertSentenceOptions alert_sentences{options_.talker, options_.manufacturer};
  for (const AlertChange& c : alert_changes) {
    out.push_back(AlfSentence(c.alert, own.utc_s.value_or(c.time_s), alert_sentences));
  }
  if (time_s - last_alert_list_s_ >= options_.alert_list_interval_s) {
    for (std::string& s : AlcSentences(alerts, alc_sequence_++, alert_sentences))
      out.push_back(std::move(s));
    last_alert_list_s_ = time_s;
  }
  if (time_s - last_heartbeat_s_ >= options_.heartbeat_interval_s) {
    out.push_back(
        HbtSentence(options_.heartbeat_interval_s, true, hbt_sequence_++, alert_sentences));
    last_heartbeat_s_ = time_s;
  }
  return out;
}

void BridgeReporter::Reset() {
  last_sent_s_.clear();
  last_name_.clear();
  last_alert_list_s_ = last_heartbeat_s_ = -1e9;
}

}  // namespace lookout
