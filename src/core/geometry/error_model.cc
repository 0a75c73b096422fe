#include "core/geometry/error_model.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include <cmath>
#include <limits>

namespace lookout {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool PositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

double OrientationDepthErrorRatio(double k, double delta_alpha_rad) {
  LOOKOUT_CHECK(PositiveFinite(k)) << "k = D/L_B must be positive and finite (got " << k << ")";
  LOOKOUT_CHECK(std::isfinite(delta_alpha_rad) && std::abs(delta_alpha_rad) < 0.5 * M_PI)
      << "orientation error must be finite and within ±90° (got " << delta_alpha_rad << " rad)";
  // Eq. (4-3), from D = (L_B/2) tan α (4-1) and D + ΔD = (L_B/2) tan(α + Δα) (4-2) with
  // tan α = 2k.
  const double tan_delta = std::tan(delta_alpha_rad);
  const double denominator = 2.0 * k * (1.0 - 2.0 * k * tan_delta);
  if (denominator <= 0.0) return kInfinity;
  return (1.0 + 4.0 * k * k) * tan_delta / denominator;
}

double MatchingErrorNormalized(double match_error_px, int width_px, double hfov_deg) {
  LOOKOUT_CHECK(std::isfinite(match_error_px))
      << "match_error_px: must be finite (got " << match_error_px << ")";
  LOOKOUT_CHECK(width_px > 0) << "width_px: must be positive (got " << width_px << ")";
  LOOKOUT_CHECK(std::isfinite(hfov_deg) && hfov_deg > 0.0 && hfov_deg < 180.0)
      << "hfov_deg: must be in (0, 180) degrees (got " << hfov_deg << ")";
  // Eq. (4-8).
  return 2.0 * match_error_px / width_px * std::tan(0.5 * DegToRad(hfov_deg));
}

StereoPointError TriangulationErrorFromMatching(const Eigen::Vector3d& point_m, double baseline_m,
                                                double epsilon) {
  LOOKOUT_CHECK(point_m.allFinite() && point_m.z() > 0.0)
      << "point must be finite and in front of the rig (Z > 0), got (" << point_m.transpose()
      << ")";
  LOOKOUT_CHECK(PositiveFinite(baseline_m))
      << "baseline_m: must be positive and finite (got " << baseline_m << ")";
  LOOKOUT_CHECK(std::isfinite(epsilon)) << "epsilon must be finite (got " << epsilon << ")";
  // The vector from the left camera (-L_B/2, 0, 0) to P: Eq. (4-7)'s [L_B/2 + X, Y, Z].
  const Eigen::Vector3d left_ray(0.5 * baseline_m + point_m.x(), point_m.y(), point_m.z());
  const double eps_z = epsilon * point_m.z();
  StereoPointError result;
  if (baseline_m <= eps_z) {
    result.bounded = false;
    for (int i = 0; i < 3; ++i) {
      result.error_m[i] = left_ray[i] == 0.0 ? 0.0 : std::copysign(kInfinity, left_ray[i]);
    }
    return result;
  }
  // Eq. (4-7).
  result.error_m = eps_z / (baseline_m - eps_z) * left_ray;
  return result;
}

double ApproxRelativeRangeError(double range_m, double baseline_m, double epsilon) {
  LOOKOUT_CHECK(PositiveFinite(baseline_m))
      << "baseline_m: must be positive and finite (got " << baseline_m << ")";
  // Eq. (4-12): Eq. (4-7)'s Z component over Z, εZ / (L_B - εZ), with L_B - εZ ≈ L_B.
  return epsilon * range_m / baseline_m;
}

void StereoErrorModel::Check() const {
  LOOKOUT_CHECK(PositiveFinite(baseline_m))
      << "baseline_m: must be a positive length in metres (got " << baseline_m << ")";
  LOOKOUT_CHECK(std::isfinite(hfov_deg) && hfov_deg > 0.0 && hfov_deg < 180.0)
      << "hfov_deg: must be a horizontal view in (0, 180) degrees (got " << hfov_deg << ")";
  LOOKOUT_CHECK(width_px > 0) << "width_px: must be a positive image width in pixels (got "
                              << width_px << ")";
  LOOKOUT_CHECK(PositiveFinite(match_error_px))
      << "match_error_px: must be a positive matching error in pixels (got " << match_error_px
      << ")";
}

double StereoErrorModel::Epsilon() const {
  Check();
  return MatchingErrorNormalized(match_error_px, width_px, hfov_deg);
}

double StereoErrorModel::RangeErrorM(double range_m) const {
  LOOKOUT_CHECK(PositiveFinite(range_m))
      << "range_m: must be a positive range in metres (got " << range_m << ")";
  const StereoPointError e =
      TriangulationErrorFromMatching(Eigen::Vector3d(0.0, 0.0, range_m), baseline_m, Epsilon());
  return e.error_m.z();  // +infinity when unbounded
}

double StereoErrorModel::RangeErrorMinusDeltaM(double range_m) const {
  LOOKOUT_CHECK(PositiveFinite(range_m))
      << "range_m: must be a positive range in metres (got " << range_m << ")";
  // With -ε the denominator L_B + εZ never vanishes.
  return TriangulationErrorFromMatching(Eigen::Vector3d(0.0, 0.0, range_m), baseline_m, -Epsilon())
      .error_m.z();
}

double StereoErrorModel::RangeErrorPercent(double range_m) const {
  return 100.0 * RangeErrorM(range_m) / range_m;
}

double StereoErrorModel::RangeAtPercent(double percent) const {
  LOOKOUT_CHECK(PositiveFinite(percent))
      << "percent: must be a positive error in per cent (got " << percent << ")";
  // Eq. (4-7) with X = Y = 0: ΔZ/Z = εZ / (L_B - εZ) = p  =>  Z = p L_B / (ε (1 + p)).
  const double p = percent / 100.0;
  return p * baseline_m / (Epsilon() * (1.0 + p));
}

double StereoErrorModel::UnboundedBeyondM() const { return baseline_m / Epsilon(); }

}  // namespace lookout
