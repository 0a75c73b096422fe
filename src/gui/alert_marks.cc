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

std::optional<QColor> TargetAlertMarks::StationColorOf(uint32_t mmsi,
                                                       const DisplayColors& colors) const {
  const auto it = stations.find(mmsi);
  if (it == stations.end()) return std::nullopt;
  if (!flash_on && stations_flashing.count(mmsi) > 0) return std::nullopt;
  return AlertColor(it->second, colors);
}

std::optional<QColor> TargetAlertMarks::ColorOf(int id, const DisplayColors& colors) const {
  const auto it = alerted.find(id);
  if (it == alerted.end()) return std::nullopt;
  if (!flash_on && flashing.count(id) > 0) return std::nullopt;
  return AlertColor(it->second, colors);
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
