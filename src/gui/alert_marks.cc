#include "gui/alert_marks.h"

#include <algorithm>

namespace lookout::gui {

bool IsTargetAlert(const AlertKey& key) {
  return key.instance > 0 && (key.identifier == static_cast<int>(AlertKind::kCpaTcpa) ||
                              key.identifier == static_cast<int>(AlertKind::kGuardZone) ||
                              key.identifier == static_cast<int>(AlertKind::kLostTarget));
}

bool FlashesTarget(AlertState state) {
  return state == AlertState::kActiveUnacknowledged || state == AlertState::kActiveSilenced;
}

bool Unacknowledged(AlertState state) {
  return FlashesTarget(state) || state == AlertState::kRectifiedUnacknowledged;
}

const QColor& AlertColor(AlertPriority priority, const DisplayColors& colors) {
  switch (priority) {
    case AlertPriority::kAlarm:
      return colors.alert_alarm;
    case AlertPriority::kWarning:
      return colors.alert_warning;
    case AlertPriority::kCaution:
      break;
  }
  return colors.alert_caution;
}

namespace {

// The colour of the symbol under `key`: its alert's while lit, nullopt for its own colour.
template <typename Key>
std::optional<QColor> LitColor(const std::map<Key, AlertPriority>& alerted,
                               const std::set<Key>& flashing, bool flash_on, Key key,
                               const DisplayColors& colors) {
  const auto it = alerted.find(key);
  if (it == alerted.end()) return std::nullopt;
  if (!flash_on && flashing.count(key) > 0) return std::nullopt;
  return AlertColor(it->second, colors);
}

}  // namespace

std::optional<QColor> TargetAlertMarks::StationColorOf(uint32_t mmsi,
                                                       const DisplayColors& colors) const {
  return LitColor(stations, stations_flashing, flash_on, mmsi, colors);
}

std::optional<QColor> TargetAlertMarks::ColorOf(int id, const DisplayColors& colors) const {
  return LitColor(alerted, flashing, flash_on, id, colors);
}

TargetAlertMarks MarksFor(const AlertSnapshot& snapshot, const std::vector<AisContact>& ais) {
  TargetAlertMarks marks;
  for (const Alert& a : snapshot.alerts) {
    // A rectified alert no longer describes the target: its symbol in the list says the rest.
    if (a.state == AlertState::kNormal || a.state == AlertState::kRectifiedUnacknowledged) continue;
    int id = a.key.instance;
    if (a.key.identifier == static_cast<int>(AlertKind::kAisCpaTcpa)) {
      const auto station = std::find_if(ais.begin(), ais.end(), [&](const AisContact& c) {
        return AisAlertInstance(c.mmsi) == a.key.instance;
      });
      if (station == ais.end()) continue;
      if (station->fused_target == 0) {
        marks.stations[station->mmsi] = a.priority;
        if (FlashesTarget(a.state)) marks.stations_flashing.insert(station->mmsi);
        continue;
      }
      id = station->fused_target;  // carried on the camera target fused with it
    } else if (!IsTargetAlert(a.key)) {
      continue;
    }
    const auto it = marks.alerted.find(id);
    if (it == marks.alerted.end() || static_cast<int>(a.priority) < static_cast<int>(it->second)) {
      marks.alerted[id] = a.priority;
    }
    if (FlashesTarget(a.state)) marks.flashing.insert(id);
    if (a.key.identifier == static_cast<int>(AlertKind::kCpaTcpa) ||
        a.key.identifier == static_cast<int>(AlertKind::kAisCpaTcpa))
      marks.cpa.insert(id);
  }
  marks.suppressed.insert(snapshot.suppressed.begin(), snapshot.suppressed.end());
  return marks;
}

}  // namespace lookout::gui
