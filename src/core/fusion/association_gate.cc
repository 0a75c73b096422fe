#include "core/fusion/association_gate.h"

#include "core/geometry/rotation.h"
#include "core/nav/angles.h"
#include "core/util/units.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {
namespace {

// Squared Mahalanobis distance, infinite for a covariance that is not positive definite.
double Mahalanobis2(const Eigen::Vector2d& d, const Eigen::Matrix2d& cov) {
  const Eigen::LLT<Eigen::Matrix2d> llt(cov);
  if (llt.info() != Eigen::Success) return INFINITY;
  return d.dot(llt.solve(d));
}

}  // namespace

GateResult GateTargetContact(const Target& target, const AisContact& contact,
                             const FusionOptions& o) {
  GateResult g;
  if (!contact.placed || !std::isfinite(contact.range_m) || contact.range_m < 1.0) return g;
  const double range = contact.range_m;
  // Line-of-sight basis at the contact: along (radial) and across.
  const Eigen::Vector2d along = contact.xz_m / range;
  const Eigen::Vector2d across(along.y(), -along.x());
  Eigen::Matrix2d basis;
  basis.row(0) = along.transpose();
  basis.row(1) = across.transpose();
  const Eigen::Vector2d delta = basis * (target.xz_m - contact.xz_m);

  const double speed_mps = std::isfinite(contact.speed_kn) ? contact.speed_kn * kKnotMps : 0.0;
  const double length = std::isfinite(contact.length_m) ? contact.length_m : o.assumed_length_m;
  // Half a hull each way: the cameras see the near side and the visible middle, uniformly
  // within +-L/2 at worst (s.d. L / sqrt(12)).
  const double hull_var = length * length / 12.0;
  const double ais_var = o.ais_position_sd_m * o.ais_position_sd_m +
                         std::pow(o.ais_latency_s * speed_mps, 2) + hull_var;
  Eigen::Matrix2d cov = basis * target.covariance.topLeftCorner<2, 2>() * basis.transpose();
  cov(0, 0) += ais_var + std::pow(o.range_bias_share * range, 2);
  cov(1, 1) += ais_var + std::pow(range * DegToRad(o.heading_sd_deg), 2);
  g.position_d2 = Mahalanobis2(delta, cov);
  g.range_residual_pct = 100.0 * (target.xz_m.norm() - range) / range;
  g.bearing_residual_deg =
      WrapDeg180(RadToDeg(std::atan2(target.xz_m.x(), target.xz_m.y())) - contact.bearing_deg);

  const bool settled = target.state == TrackState::kTracking && target.true_motion_valid &&
                       std::isfinite(target.speed_kn) &&
                       target.speed_sd_kn <= o.settled_speed_sd_kn &&
                       (target.speed_kn < 3.0 || target.course_sd_deg <= o.settled_course_sd_deg);
  if (settled && contact.velocity_mps.allFinite()) {
    const double c = DegToRad(target.course_deg);
    const Eigen::Vector2d v_cam =
        target.speed_kn * kKnotMps * Eigen::Vector2d(std::sin(c), std::cos(c));
    Eigen::Matrix2d v_cov = target.covariance.bottomRightCorner<2, 2>();
    // AIS: SOG along its course, COG across; the SOG term also holds own velocity's error.
    const double v = contact.velocity_mps.norm();
    const Eigen::Vector2d unit = v > 1e-3 ? Eigen::Vector2d(contact.velocity_mps / v) : along;
    const Eigen::Vector2d side(unit.y(), -unit.x());
    const double sog_var = std::pow(o.sog_sd_kn * kKnotMps, 2);
    const double cog_var = std::pow(v * DegToRad(o.cog_sd_deg), 2) + sog_var;
    v_cov += sog_var * unit * unit.transpose() + cog_var * side * side.transpose();
    g.vector_compared = true;
    g.velocity_d2 = Mahalanobis2(v_cam - contact.velocity_mps, v_cov);
  }
  g.in_gate = g.position_d2 <= o.gate_chi2 && (!g.vector_compared || g.velocity_d2 <= o.gate_chi2);
  return g;
}

}  // namespace lookout
