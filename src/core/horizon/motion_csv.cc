#include "core/horizon/motion_csv.h"

#include <algorithm>

namespace lookout {
namespace {

const char* HullState(const CameraRotation& c) {
  return c.measured ? "measured" : c.held ? "held" : "calibrated";
}

}  // namespace

void WriteMotionCsvHeader(std::ostream& out) {
  out << "frame,time_s,attitude_source,roll_deg,pitch_deg,fit_residual_px";
  for (const char* side : {"left", "right"}) {
    out << "," << side << "_line_found," << side << "_theta_deg," << side << "_v_px," << side
        << "_confidence";
  }
  for (const char* side : {"left", "right"}) {
    out << "," << side << "_hull_state," << side << "_phi_x_deg," << side << "_phi_y_deg," << side
        << "_phi_z_deg," << side << "_hull_rms_px," << side << "_hull_points";
  }
  out << "\n";
}

void WriteMotionCsvRow(std::ostream& out, int64_t frame, double time_s, const ShipMotion& m) {
  out << frame << "," << time_s << "," << AttitudeSourceName(m.source) << "," << m.attitude.roll_deg
      << "," << m.attitude.pitch_deg << ",";
  if (m.estimate.valid) out << m.estimate.residual_px;
  for (const SeaSkyLine& line : m.lines) {
    out << "," << (line.found ? 1 : 0) << ",";
    if (line.found)
      out << line.theta_deg << "," << line.v_px << "," << line.confidence;
    else
      out << ",,";
  }
  for (const CameraRotation& c : m.cameras) {
    const auto used = std::count_if(c.points.begin(), c.points.end(),
                                    [](const HullPointFix& p) { return p.used; });
    out << "," << HullState(c) << ",";
    if (c.has_phi()) {
      out << c.phi_deg.x() << "," << c.phi_deg.y() << "," << c.phi_deg.z() << "," << c.rms_px;
    } else {
      out << ",,,";
    }
    out << "," << used;
  }
  out << "\n";
}

}  // namespace lookout
