#pragma once

#include "core/alert/bridge_alerts.h"
#include "gui/display_colors.h"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <QColor>

namespace lookout::gui {

// True for the alerts about one target (CPA/TCPA, guard zone, lost target): their instance is
// the target number. The sensor alerts' instances are cameras, not targets.
bool IsTargetAlert(const AlertKey& key);
// An alert still waiting for the officer while its condition lasts: active-unacknowledged or
// active-silenced (silenced is not acknowledged). Its target flashes until acknowledged.
bool FlashesTarget(AlertState state);
// Not acknowledged yet, whether active or rectified: its symbol in the alert list flashes.
bool Unacknowledged(AlertState state);
// The colour of a priority in `colors`.
const QColor& AlertColor(AlertPriority priority, const DisplayColors& colors);

// What the views (video overlays, plan, target table) show of the alerts about each target
// (issue 19): the target lit in its alert's colour, flashing at about 1 Hz while the alert
// is active and unacknowledged, steady once acknowledged; the CPA point of a CPA/TCPA alarm;
// the targets whose alerts the officer suppressed.
struct TargetAlertMarks {
  std::map<int, AlertPriority> alerted;  // targets with an alert not normal: the highest priority
  std::set<int> flashing;                // ... of which one is active and unacknowledged
  std::set<int> cpa;                     // targets with an active CPA/TCPA alarm
  std::set<int> suppressed;              // target numbers whose alerts are suppressed
  // AIS stations no camera target is fused with, by MMSI, with a CPA/TCPA alarm not normal: the
  // highest priority, and those active and unacknowledged (their triangle flashes).
  std::map<uint32_t, AlertPriority> stations;
  std::set<uint32_t> stations_flashing;
  bool flash_on = true;  // the flash's phase: lit (true) or dark

  // The colour target `id` is drawn in now: its alert's while lit, nullopt for its own
  // colour (no alert, or the dark phase of the flash).
  std::optional<QColor> ColorOf(int id, const DisplayColors& colors) const;
  // The same for an AIS station's symbol.
  std::optional<QColor> StationColorOf(uint32_t mmsi, const DisplayColors& colors) const;
  bool operator==(const TargetAlertMarks& o) const {
    return alerted == o.alerted && flashing == o.flashing && cpa == o.cpa &&
           suppressed == o.suppressed && stations == o.stations &&
           stations_flashing == o.stations_flashing && flash_on == o.flash_on;
  }
  bool operator!=(const TargetAlertMarks& o) const { return !(*this == o); }
};

// The marks of the alerts in `snapshot`; flash_on stays true. An AIS station's alarm marks the
// camera target fused with it in `ais` (the frame's contacts), else the station.
TargetAlertMarks MarksFor(const AlertSnapshot& snapshot, const std::vector<AisContact>& ais = {});

}  // namespace lookout::gui
