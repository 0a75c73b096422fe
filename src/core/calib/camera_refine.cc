#include "core/calib/camera_refine.h"

#include "core/util/check.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace lookout {
namespace {

// Parameter vector layout: φ (3, deg), position (3, m), αu, αv, u0, v0, β, k1, k2.
constexpr int kParams = 13;

Eigen::Matrix<double, kParams, 1> Pack(const RigCamera& c) {
  Eigen::Matrix<double, kParams, 1> x;
  const Intrinsics& in = c.intrinsics;
  x << c.phi_deg, c.position_ship_m, in.alpha_u, in.alpha_v, in.u0, in.v0, in.beta, c.distortion.k1,
      c.distortion.k2;
  return x;
}

RigCamera Unpack(const Eigen::Matrix<double, kParams, 1>& x, RigCamera c) {
  c.phi_deg = x.segment<3>(0);
  c.position_ship_m = x.segment<3>(3);
  c.intrinsics.alpha_u = x(6);
  c.intrinsics.alpha_v = x(7);
  c.intrinsics.u0 = x(8);
  c.intrinsics.v0 = x(9);
  c.intrinsics.beta = x(10);
  c.distortion.k1 = x(11);
  c.distortion.k2 = x(12);
  return c;
}

std::vector<int> FreeParameters(const RefineMask& m) {
  std::vector<int> free;
  if (m.pose)
    for (int i = 0; i < 6; ++i) free.push_back(i);
  if (m.intrinsics)
    for (int i = 6; i < 10; ++i) free.push_back(i);
  if (m.skew) free.push_back(10);
  if (m.radial) {
    free.push_back(11);
    free.push_back(12);
  }
  return free;
}

// Finite-difference steps that move a pixel by roughly 1e-4 px.
double Step(int i, const RigCamera& c) {
  if (i < 3) return 1e-6;  // degrees
  if (i < 6) return 1e-6 * std::max(1.0, c.position_ship_m.norm());
  if (i < 11) return 1e-4;  // pixels
  return 1e-7;              // k1, k2
}

Eigen::VectorXd Residuals(const std::vector<SurveyedPoint>& points, const RigCamera& c) {
  Eigen::VectorXd r(2 * points.size());
  if (!(c.intrinsics.alpha_u > 0 && c.intrinsics.alpha_v > 0)) {  // a step out of bounds
    r.setConstant(std::numeric_limits<double>::infinity());
    return r;
  }
  const Camera cam(c.intrinsics, c.distortion, c.CameraFromShip(), c.position_ship_m);
  for (size_t i = 0; i < points.size(); ++i) {
    const std::optional<Eigen::Vector2d> px = cam.Project(points[i].position_m);
    // A point behind the camera is pushed far off rather than dropped, so the fit avoids it.
    const Eigen::Vector2d e =
        px ? Eigen::Vector2d(*px - points[i].pixel) : Eigen::Vector2d(1e6, 1e6);
    r.segment<2>(2 * i) = e;
  }
  return r;
}

Eigen::MatrixXd Jacobian(const std::vector<SurveyedPoint>& points,
                         const Eigen::Matrix<double, kParams, 1>& x, const RigCamera& base,
                         const std::vector<int>& free) {
  Eigen::MatrixXd j(2 * points.size(), free.size());
  for (size_t k = 0; k < free.size(); ++k) {
    const double h = Step(free[k], base);
    Eigen::Matrix<double, kParams, 1> hi = x, lo = x;
    hi(free[k]) += h;
    lo(free[k]) -= h;
    j.col(k) =
        (Residuals(points, Unpack(hi, base)) - Residuals(points, Unpack(lo, base))) / (2 * h);
  }
  return j;
}

// Horizontal direction (deg) of the ray through the image centre, in the points' frame.
double CenterBearingDeg(const RigCamera& c) {
  const Camera cam(c.intrinsics, c.distortion, c.CameraFromShip(), c.position_ship_m);
  const Eigen::Vector3d d = cam.Unproject(
      Eigen::Vector2d((c.intrinsics.width_px - 1) / 2.0, (c.intrinsics.height_px - 1) / 2.0));
  return std::atan2(d.x(), d.z()) * 180.0 / M_PI;
}

}  // namespace

CameraCalibration RefineCamera(const std::vector<SurveyedPoint>& points, const RigCamera& initial,
                               const RefineOptions& options) {
  const std::vector<int> free = FreeParameters(options.mask);
  LOOKOUT_CHECK(2 * points.size() > free.size())
      << "refinement: " << points.size() << " points cannot determine " << free.size()
      << " parameters";
  Eigen::Matrix<double, kParams, 1> x = Pack(initial);
  Eigen::VectorXd r = Residuals(points, initial);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  CameraCalibration out;
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    const Eigen::MatrixXd j = Jacobian(points, x, initial, free);
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd dx = a.ldlt().solve(-g);
      Eigen::Matrix<double, kParams, 1> next = x;
      for (size_t k = 0; k < free.size(); ++k) next(free[k]) += dx(k);
      const Eigen::VectorXd rn = Residuals(points, Unpack(next, initial));
      if (rn.allFinite() && rn.squaredNorm() < cost) {
        const double gain = (cost - rn.squaredNorm()) / std::max(cost, 1e-300);
        x = next;
        r = rn;
        cost = rn.squaredNorm();
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (gain < options.tolerance) it = options.max_iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  out.camera = Unpack(x, initial);
  // Covariance σ² (JᵀJ)⁻¹ at the solution, σ² from the residuals' degrees of freedom.
  const Eigen::MatrixXd j = Jacobian(points, x, initial, free);
  const int dof = static_cast<int>(2 * points.size() - free.size());
  const double sigma2 = dof > 0 ? cost / dof : 0.0;
  const Eigen::MatrixXd cov =
      sigma2 *
      (j.transpose() * j).ldlt().solve(Eigen::MatrixXd::Identity(free.size(), free.size()));
  Eigen::VectorXd bearing_grad(free.size());
  const double b0 = CenterBearingDeg(out.camera);
  for (size_t k = 0; k < free.size(); ++k) {
    const int i = free[k];
    if (i < 3)
      out.sigma_phi_deg(i) = std::sqrt(cov(k, k));
    else if (i < 6)
      out.sigma_position_m(i - 3) = std::sqrt(cov(k, k));
    else if (i >= 11)
      out.sigma_k12(i - 11) = std::sqrt(cov(k, k));
    Eigen::Matrix<double, kParams, 1> hi = x;
    hi(i) += Step(i, initial);
    bearing_grad(k) = (CenterBearingDeg(Unpack(hi, initial)) - b0) / Step(i, initial);
  }
  out.sigma_center_bearing_deg = std::sqrt(std::max(0.0, bearing_grad.dot(cov * bearing_grad)));
  const Camera cam(out.camera.intrinsics, out.camera.distortion, out.camera.CameraFromShip(),
                   out.camera.position_ship_m);
  for (size_t i = 0; i < points.size(); ++i) {
    PointResidual res;
    res.name = points[i].name;
    res.observed_px = points[i].pixel;
    res.reprojected_px = points[i].pixel + r.segment<2>(2 * i);
    res.error_px = r.segment<2>(2 * i).norm();
    out.residuals.push_back(res);
  }
  out.rms_px = RmsError(out.residuals);
  out.method = "refined";
  return out;
}

}  // namespace lookout
