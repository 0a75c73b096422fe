#include "core/pipeline/track_rows.h"

namespace lookout {

TrackRow ToTrackRow(const FrameResult& frame, const Target& target) {
  TrackRow row;
  row.frame = frame.frame_index;
  row.time_s = frame.time_s;
  row.id = target.id;
  row.state = TrackStateName(target.state);
  row.range_m = target.range_m;
  row.bearing_deg = target.bearing_deg;
  row.x_m = target.xz_m.x();
  row.z_m = target.xz_m.y();
  row.course_deg = target.course_deg;
  row.speed_kn = target.speed_kn;
  row.cpa_m = target.cpa_m;
  row.tcpa_s = target.tcpa_s;
  row.length_m = target.length_m;
  row.confidence = target.confidence;
  row.vector_valid = target.vector_valid;
  for (const TargetIdentity& identity : frame.identities) {
    if (identity.target_id != target.id || identity.source != TargetSource::kFused) continue;
    row.source = TargetSourceName(identity.source);
    row.mmsi = identity.mmsi;
    row.name = identity.name;
  }
  return row;
}

}  // namespace lookout
