#pragma once

#include "core/horizon/ship_motion.h"

#include <cstdint>
#include <ostream>

namespace lookout {

// Per-frame report of the motion stage (`lookout process --motion-csv`): the attitude and where
// it came from, each camera's sea-sky line, and each camera's rotation to the ship from the hull
// points with its residual and state (measured, held: the last good one kept, calibrated).
//   frame,time_s,attitude_source,roll_deg,pitch_deg,fit_residual_px,
//   left_line_found,left_theta_deg,left_v_px,left_confidence, right_... (the same),
//   left_hull_state,left_phi_x_deg,left_phi_y_deg,left_phi_z_deg,left_hull_rms_px,left_hull_points,
//   right_...
void WriteMotionCsvHeader(std::ostream& out);
void WriteMotionCsvRow(std::ostream& out, int64_t frame, double time_s, const ShipMotion& motion);

}  // namespace lookout
