#include "core/alert/alert_manager.h"

#include "core/util/check.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace lookout {

const char* AlertPriorityName(AlertPriority priority) {
  switch (priority) {
    case AlertPriority::kAlarm:
      return "alarm";
    case AlertPriority::kWarning:
      return "warning";
    case AlertPriority::kCaution:
      return "caution";
  }
  return "?";
}

const char* AlertStateName(AlertState state) {
  switch (state) {
    case AlertState::kNormal:
      return "normal";
    case AlertState::kActiveUnacknowledged:
      return "active-unacknowledged";
    case AlertState::kActiveSilenced:
      return "active-silenced";
    case AlertState::kActiveAcknowledged:
      return "active-acknowledged";
    case AlertState::kRectifiedUnacknowledged:
      return "rectified-unacknowledged";
  }
  return "?";
}

void AlertManagerOptions::Check() const {
  LOOKOUT_CHECK(silence_s >= 1.0 && silence_s <= 600.0)
      << "alerts.silence_s: " << silence_s << " is outside 1..600 s";
}

AlertManager::AlertManager(AlertManagerOptions options) : options_(options) { options_.Check(); }

void AlertManager::SetOptions(const AlertManagerOptions& options) {
  options.Check();
  options_ = options;
}

void AlertManager::Change(Alert& alert, AlertState state, double time_s, const char* cause) {
  alert.state = state;
  alert.changed_s = time_s;
  alert.revision = alert.revision % 99 + 1;  // ALF revision counter wraps 99 -> 1
  changes_.push_back({time_s, alert, cause});
}

void AlertManager::Update(double time_s, const std::vector<AlertCondition>& active) {
  std::set<AlertKey> now;
  for (const AlertCondition& c : active) {
    now.insert(c.key);
    auto it = alerts_.find(c.key);
    if (it == alerts_.end()) {
      Alert alert{c.key, c.priority, c.category, AlertState::kNormal, c.text, time_s, time_s};
      alert.revision = 0;
      it = alerts_.emplace(c.key, alert).first;
    }
    Alert& a = it->second;
    a.text = c.text;  // values in the text follow the condition without a new revision
    if (a.state == AlertState::kNormal || a.state == AlertState::kRectifiedUnacknowledged) {
      a.raised_s = time_s;
      a.priority = c.priority;
      a.category = c.category;
      // A caution is shown, never sounded nor acknowledged (IEC 62923-1).
      Change(a,
             c.priority == AlertPriority::kCaution ? AlertState::kActiveAcknowledged
                                                   : AlertState::kActiveUnacknowledged,
             time_s, "raised");
    }
  }
  for (auto it = alerts_.begin(); it != alerts_.end();) {
    Alert& a = it->second;
    if (now.count(it->first) == 0) {
      if (a.state == AlertState::kActiveAcknowledged) {
        Change(a, AlertState::kNormal, time_s, "normal");
      } else if (a.state == AlertState::kActiveUnacknowledged ||
                 a.state == AlertState::kActiveSilenced) {
        Change(a, AlertState::kRectifiedUnacknowledged, time_s, "rectified");
      }
    } else if (a.state == AlertState::kActiveSilenced && time_s >= a.silenced_until_s) {
      Change(a, AlertState::kActiveUnacknowledged, time_s, "re-sounded");
    }
    it = a.state == AlertState::kNormal ? alerts_.erase(it) : std::next(it);
  }
}

bool AlertManager::Acknowledge(const AlertKey& key, double time_s, AlertSource from) {
  const auto it = alerts_.find(key);
  if (it == alerts_.end()) return false;
  Alert& a = it->second;
  if (from == AlertSource::kCentralDisplay && a.category == AlertCategory::kA) return false;
  switch (a.state) {
    case AlertState::kActiveUnacknowledged:
    case AlertState::kActiveSilenced:
      Change(a, AlertState::kActiveAcknowledged, time_s, "acknowledged");
      return true;
    case AlertState::kRectifiedUnacknowledged:
      Change(a, AlertState::kNormal, time_s, "acknowledged");
      alerts_.erase(it);
      return true;
    default:
      return false;
  }
}

int AlertManager::AcknowledgeAll(double time_s) {
  std::vector<AlertKey> keys;
  for (const auto& [key, alert] : alerts_) keys.push_back(key);
  int changed = 0;
  for (const AlertKey& key : keys) changed += Acknowledge(key, time_s) ? 1 : 0;
  return changed;
}

bool AlertManager::Silence(const AlertKey& key, double time_s) {
  const auto it = alerts_.find(key);
  if (it == alerts_.end() || it->second.state != AlertState::kActiveUnacknowledged) return false;
  it->second.silenced_until_s = time_s + options_.silence_s;
  Change(it->second, AlertState::kActiveSilenced, time_s, "silenced");
  return true;
}

int AlertManager::SilenceAll(double time_s) {
  int changed = 0;
  for (auto& [key, alert] : alerts_) changed += Silence(key, time_s) ? 1 : 0;
  return changed;
}

std::vector<Alert> AlertManager::Current() const {
  std::vector<Alert> list;
  for (const auto& [key, alert] : alerts_) list.push_back(alert);
  std::sort(list.begin(), list.end(), [](const Alert& a, const Alert& b) {
    return std::make_tuple(static_cast<int>(a.priority), -a.raised_s, a.key) <
           std::make_tuple(static_cast<int>(b.priority), -b.raised_s, b.key);
  });
  return list;
}

std::optional<AlertPriority> AlertManager::Sounding() const {
  std::optional<AlertPriority> loudest;
  for (const auto& [key, a] : alerts_) {
    if (a.state != AlertState::kActiveUnacknowledged || a.priority == AlertPriority::kCaution) {
      continue;
    }
    if (!loudest || static_cast<int>(a.priority) < static_cast<int>(*loudest)) loudest = a.priority;
  }
  return loudest;
}

std::vector<AlertChange> AlertManager::TakeChanges() {
  std::vector<AlertChange> out;
  out.swap(changes_);
  return out;
}

void AlertManager::Reset() {
  alerts_.clear();
  changes_.clear();
}

}  // namespace lookout
