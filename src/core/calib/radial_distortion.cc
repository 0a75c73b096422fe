#include "core/calib/radial_distortion.h"

#include "core/util/check.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {
namespace {

// Squared radius of Eq. (2-34) in normalised units, measured on the observed pixel.
double RadiusSquared(const Eigen::Vector2d& pixel, const Intrinsics& k) {
  const double x = (pixel.x() - k.u0) / k.alpha_u;
  const double y = (pixel.y() - k.v0) / k.alpha_v;
  return x * x + y * y;
}

// The observed pixel moved to where a distortion-free lens would have put it (Eq. 2-34).
Eigen::Vector2d Corrected(const Eigen::Vector2d& pixel, const Intrinsics& k,
                          const Eigen::Vector2d& k12) {
  const double r2 = RadiusSquared(pixel, k);
  const double s = 1.0 + k12(0) * r2 + k12(1) * r2 * r2;
  return Eigen::Vector2d(k.u0 + (pixel.x() - k.u0) * s, k.v0 + (pixel.y() - k.v0) * s);
}

double RawRms(const std::vector<SurveyedPoint>& points, const DltResult& dlt,
              const Eigen::Vector2d& k12) {
  // The model's prediction of the raw pixel: the corrected observation must hit P X, so the
  // residual is measured between the corrected raw point and P X (in corrected pixels, which
  // differ from raw ones by the small scale factor only).
  double sum = 0.0;
  for (const SurveyedPoint& p : points) {
    const Eigen::Vector2d ideal = (dlt.projection * p.position_m.homogeneous()).hnormalized();
    sum += (Corrected(p.pixel, dlt.parts.intrinsics, k12) - ideal).squaredNorm();
  }
  return std::sqrt(sum / points.size());
}

}  // namespace

Eigen::Vector2d EstimateRadialDistortion(const std::vector<SurveyedPoint>& observed,
                                         const DltResult& calibration) {
  const Intrinsics& k = calibration.parts.intrinsics;
  const int n = static_cast<int>(observed.size());
  Eigen::MatrixXd a(2 * n, 2);  // Eq. (2-37)
  Eigen::VectorXd b(2 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& u = observed[i].pixel;
    const Eigen::Vector2d ideal =
        (calibration.projection * observed[i].position_m.homogeneous()).hnormalized();
    const double r2 = RadiusSquared(u, k);
    a(i, 0) = (u.x() - k.u0) * r2;  // Eq. (2-35)
    a(i, 1) = (u.x() - k.u0) * r2 * r2;
    b(i) = ideal.x() - u.x();
    a(n + i, 0) = (u.y() - k.v0) * r2;  // Eq. (2-36)
    a(n + i, 1) = (u.y() - k.v0) * r2 * r2;
    b(n + i) = ideal.y() - u.y();
  }
  const Eigen::Vector2d k12 = a.colPivHouseholderQr().solve(b);
  LOOKOUT_CHECK(k12.allFinite()) << "radial distortion: the points do not determine k1 and k2 "
                                    "(they all lie near the principal point: add points near "
                                    "the image edges)";
  return k12;
}

RadialDistortionResult CalibrateWithRadialDistortion(const std::vector<SurveyedPoint>& points,
                                                     const RadialDistortionOptions& options) {
  RadialDistortionResult result;
  result.dlt = SolveDlt(points, options.dlt);
  Eigen::Vector2d k12 = Eigen::Vector2d::Zero();
  double last_change = 0.0;
  result.rms_history_px.push_back(result.dlt.rms_px);
  // With noisy points the iteration can wander; the best fit seen is what is returned.
  RadialDistortionResult best = result;
  double best_rms = result.dlt.rms_px;
  for (int it = 1; it <= options.max_iterations; ++it) {
    // r is measured on the raw observations, so each estimate is the whole k1, k2, not an
    // increment: the iteration stops when the calibration on the corrected points no longer
    // changes it.
    const Eigen::Vector2d next = EstimateRadialDistortion(points, result.dlt);
    std::vector<SurveyedPoint> corrected = points;
    for (SurveyedPoint& p : corrected)
      p.pixel = Corrected(p.pixel, result.dlt.parts.intrinsics, next);
    result.dlt = SolveDlt(corrected, options.dlt);
    const double change = (next - k12).cwiseAbs().maxCoeff();
    k12 = next;
    result.iterations = it;
    result.rms_history_px.push_back(RawRms(points, result.dlt, k12));
    if (result.rms_history_px.back() < best_rms) {
      best_rms = result.rms_history_px.back();
      best.dlt = result.dlt;
      best.distortion.k1 = k12(0);
      best.distortion.k2 = k12(1);
    }
    // Linear convergence at rate ρ leaves change · ρ / (1 - ρ) still to go.
    const double rate = last_change > 0 ? std::min(change / last_change, 0.9999) : 0.5;
    last_change = change;
    if (it >= 3 && change * rate / (1 - rate) < options.tolerance) {
      result.converged = true;
      break;
    }
  }
  best.iterations = result.iterations;
  best.converged = result.converged;
  best.rms_history_px = result.rms_history_px;
  best.distortion.model = DistortionModel::kRadialCorrective;
  if (best_rms == result.dlt.rms_px && best.distortion.k1 == 0.0) best.distortion.k2 = 0.0;
  return best;
}

}  // namespace lookout
