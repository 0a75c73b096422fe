#pragma once

#include "core/fusion/target_identity.h"
#include "core/pipeline/frame_result.h"
#include "core/track/target.h"

#include <cstdint>
#include <optional>
#include <vector>

#include <QString>

namespace lookout::gui {

// One row of the target table (issue 18): a camera target, with its AIS partner when fused,
// or an AIS station the cameras do not see (beyond their range or outside their view).
struct TargetRow {
  Target target;  // an AIS-only station's: its figures, id AisRowId(mmsi), vector valid
  TargetSource source = TargetSource::kCamera;
  uint32_t mmsi = 0;  // fused or AIS only
  QString name;       // the AIS name, empty until its static data arrived
  // The frame had AIS at all: a camera target without a partner is then marked "no AIS",
  // the small craft that AIS (and often radar) miss.
  bool ais_present = false;
  // Own ship's true heading at the frame: bearing and course are shown true ("T"); empty:
  // shown from own heading (the target's own figures are always relative to it).
  std::optional<double> heading_deg;
  uint32_t candidate_mmsi = 0;  // camera: the AIS station it is being paired with (0: none)
};

// AIS-only rows are numbered by their MMSI, negative so no target number can clash.
inline int AisRowId(uint32_t mmsi) { return -static_cast<int>(mmsi); }

// The rows of a frame: its targets in order, then the AIS stations that are placed (own
// position and heading known) and fused with no target.
std::vector<TargetRow> MakeTargetRows(const FrameResult& result);
// Rows for bare targets (no AIS).
std::vector<TargetRow> CameraRows(const std::vector<Target>& targets);
// An AIS station as a target, for the table and the plan: placed, moving by its SOG/COG.
Target AisTarget(const AisContact& contact, double time_s);

}  // namespace lookout::gui
