#include "cli/calibrate_report.h"

#include "core/util/units.h"

#include <cstdio>
#include <sstream>

namespace lookout::cli {
namespace {

std::string Fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

}  // namespace

std::string CameraText(const std::string& title, const RigCamera& c, bool has_pose) {
  const Intrinsics& k = c.intrinsics;
  const Distortion& d = c.distortion;
  std::ostringstream t;
  t << title << "\n"
    << "  K  [" << Fmt("%10.3f %8.3f %9.3f", k.alpha_u, k.beta, k.u0) << "]   image " << k.width_px
    << "x" << k.height_px << ", horizontal view " << Fmt("%.3f", k.HfovDeg()) << " deg\n"
    << "     [" << Fmt("%10.3f %8.3f %9.3f", 0.0, k.alpha_v, k.v0) << "]\n"
    << "     [" << Fmt("%10.3f %8.3f %9.3f", 0.0, 0.0, 1.0) << "]\n"
    << "  distortion " << DistortionModelName(d.model)
    << Fmt(": k1 %.6f k2 %.6f p1 %.6f p2 %.6f", d.k1, d.k2, d.p1, d.p2) << Fmt(" k3 %.6f", d.k3)
    << "\n";
  if (has_pose) {
    const Eigen::Matrix3d r = c.CameraFromShip();
    t << "  R (camera from ship, Eq. 7-2: phi x/y/z "
      << Fmt("%.4f %.4f %.4f", c.phi_deg.x(), c.phi_deg.y(), c.phi_deg.z()) << " deg)\n";
    for (int i = 0; i < 3; ++i)
      t << "     [" << Fmt("%9.6f %9.6f %9.6f", r(i, 0), r(i, 1), r(i, 2)) << "]\n";
    t << "  T (centre in the ship frame) "
      << Fmt("%.4f %.4f %.4f", c.position_ship_m.x(), c.position_ship_m.y(), c.position_ship_m.z())
      << " m\n";
  }
  return t.str();
}

nlohmann::json CameraJson(const RigCamera& c, bool has_pose) {
  const Intrinsics& k = c.intrinsics;
  nlohmann::json j{{"width_px", k.width_px},
                   {"height_px", k.height_px},
                   {"alpha_u", k.alpha_u},
                   {"alpha_v", k.alpha_v},
                   {"beta", k.beta},
                   {"u0", k.u0},
                   {"v0", k.v0},
                   {"distortion",
                    {{"k1", c.distortion.k1},
                     {"k2", c.distortion.k2},
                     {"p1", c.distortion.p1},
                     {"p2", c.distortion.p2},
                     {"k3", c.distortion.k3}}}};
  if (has_pose) {
    j["phi_deg"] = {c.phi_deg.x(), c.phi_deg.y(), c.phi_deg.z()};
    j["position_ship_m"] = {c.position_ship_m.x(), c.position_ship_m.y(), c.position_ship_m.z()};
  }
  return j;
}

std::string ResidualsText(const std::vector<PointResidual>& residuals, int worst) {
  std::ostringstream t;
  int outliers = 0;
  for (const PointResidual& r : residuals) outliers += r.outlier;
  t << "  reprojection RMS " << Fmt("%.3f", RmsError(residuals)) << " px over " << residuals.size()
    << " points (" << outliers << " flagged as outliers)\n  worst points:\n";
  for (int i : WorstResiduals(residuals, worst)) {
    const PointResidual& r = residuals[i];
    t << "    " << r.name
      << Fmt(": %.3f px at (%.2f, %.2f)", r.error_px, r.observed_px.x(), r.observed_px.y())
      << (r.outlier ? "  OUTLIER: check the click and the survey" : "") << "\n";
  }
  return t.str();
}

nlohmann::json ResidualsJson(const std::vector<PointResidual>& residuals) {
  nlohmann::json a = nlohmann::json::array();
  for (const PointResidual& r : residuals) {
    a.push_back({{"name", r.name},
                 {"error_px", r.error_px},
                 {"outlier", r.outlier},
                 {"u_px", r.observed_px.x()},
                 {"v_px", r.observed_px.y()}});
  }
  return a;
}

std::string BoardViewsText(const BoardCalibration& cal) {
  std::ostringstream t;
  t << "  RMS " << Fmt("%.3f", cal.rms_px) << " px over " << cal.views_used << " of "
    << cal.views.size() << " views\n";
  for (const BoardView& v : cal.views) {
    t << "    " << v.label << ": "
      << (v.found ? Fmt("%.3f px", v.rms_px) + (v.rejected ? "  REJECTED" : "") : v.reason) << "\n";
  }
  return t.str();
}

nlohmann::json BoardViewsJson(const BoardCalibration& cal) {
  nlohmann::json a = nlohmann::json::array();
  for (const BoardView& v : cal.views) {
    a.push_back({{"label", v.label},
                 {"found", v.found},
                 {"rms_px", v.rms_px},
                 {"rejected", v.rejected},
                 {"reason", v.reason}});
  }
  return {{"rms_px", cal.rms_px}, {"views_used", cal.views_used}, {"views", a}};
}

std::string RigReportText(const RigCalibrationReport& r) {
  std::ostringstream t;
  t << "rig: baseline " << Fmt("%.4f", r.baseline_m) << " m; right camera relative to left: phi "
    << Fmt("%.4f %.4f %.4f", r.relative_phi_deg.x(), r.relative_phi_deg.y(), r.relative_phi_deg.z())
    << " deg\n  relative yaw uncertainty " << Fmt("%.5f", r.sigma_relative_yaw_deg)
    << " deg = " << Fmt("%.3f", r.sigma_disparity_px) << " px of disparity\n"
    << "  expected range error (1 sigma):      calibration   matching ("
    << Fmt("%.2f", r.matching_error_px) << " px)   both\n";
  for (const RigCalibrationReport::AtRange* a : {&r.at_1nm, &r.at_2nm}) {
    t << Fmt("    at %.0f m (%.0f NM):", a->range_m, a->range_m / kNauticalMileM)
      << Fmt("%15.1f m %15.1f m %9.1f m", a->calibration_m, a->matching_m, a->total_m)
      << Fmt("  (%.2f %%)", 100 * a->total_m / a->range_m) << "\n";
  }
  return t.str();
}

nlohmann::json RigReportJson(const RigCalibrationReport& r) {
  const auto at = [](const RigCalibrationReport::AtRange& a) {
    return nlohmann::json{{"range_m", a.range_m},
                          {"calibration_m", a.calibration_m},
                          {"matching_m", a.matching_m},
                          {"total_m", a.total_m}};
  };
  return {{"baseline_m", r.baseline_m},
          {"relative_phi_deg",
           {r.relative_phi_deg.x(), r.relative_phi_deg.y(), r.relative_phi_deg.z()}},
          {"sigma_relative_yaw_deg", r.sigma_relative_yaw_deg},
          {"sigma_disparity_px", r.sigma_disparity_px},
          {"at_1nm", at(r.at_1nm)},
          {"at_2nm", at(r.at_2nm)}};
}

}  // namespace lookout::cli
