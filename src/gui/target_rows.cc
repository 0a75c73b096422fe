#include "gui/target_rows.h"

#include <map>

namespace lookout::gui {

Target AisTarget(const AisContact& c, double time_s) {
  Target t;
  t.id = AisRowId(c.mmsi);
  t.state = c.lost ? TrackState::kLost : TrackState::kTracking;
  t.time_s = time_s;
  t.xz_m = c.xz_m;
  t.velocity_rel_mps = c.velocity_rel_mps;
  t.range_m = c.range_m;
  t.bearing_deg = c.bearing_deg;
  t.course_deg = c.course_deg;
  t.speed_kn = c.speed_kn;
  t.true_motion_valid = true;  // AIS reports motion over ground
  t.vector_valid = true;       // as the station reports it; its own error is not known here
  t.cpa_m = c.cpa_m;
  t.tcpa_s = c.tcpa_s;
  t.bcr_m = c.bcr_m;
  t.bct_s = c.bct_s;
  t.length_m = c.length_m;
  t.confidence = 1.0;
  return t;
}

std::vector<TargetRow> CameraRows(const std::vector<Target>& targets) {
  std::vector<TargetRow> rows;
  rows.reserve(targets.size());
  for (const Target& t : targets) rows.push_back({t, TargetSource::kCamera, 0, {}, false, {}});
  return rows;
}

std::vector<TargetRow> MakeTargetRows(const FrameResult& r) {
  std::vector<TargetRow> rows = CameraRows(r.targets);
  const bool ais_present = !r.ais.empty();
  std::map<int, const TargetIdentity*> identity_of;
  for (const TargetIdentity& i : r.identities) identity_of[i.target_id] = &i;
  for (TargetRow& row : rows) {
    row.ais_present = ais_present;
    const auto it = identity_of.find(row.target.id);
    if (it == identity_of.end()) continue;
    row.candidate_mmsi = it->second->candidate_mmsi;
    if (it->second->source != TargetSource::kFused) continue;
    row.source = TargetSource::kFused;
    row.mmsi = it->second->mmsi;
    row.name = QString::fromStdString(it->second->name);
  }
  for (const AisContact& c : r.ais) {
    if (c.fused_target != 0 || !c.placed) continue;
    rows.push_back({AisTarget(c, r.time_s),
                    TargetSource::kAis,
                    c.mmsi,
                    QString::fromStdString(c.name),
                    true,
                    {}});
  }
  for (TargetRow& row : rows) row.heading_deg = r.own_ship.heading_deg;
  return rows;
}

}  // namespace lookout::gui
