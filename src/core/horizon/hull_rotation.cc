#include "core/horizon/hull_rotation.h"

#include "core/util/check.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace lookout {
namespace {

constexpr double kStepDeg = 1e-4;  // central differences of the projection in φ

// Stacked projections (u0, v0, u1, v1, ...) for camera angles phi; false when one is behind.
bool ProjectAll(RigCamera camera, const Eigen::Vector3d& phi_deg,
                const std::vector<Eigen::Vector3d>& ship_m, Eigen::VectorXd* out) {
  camera.phi_deg = phi_deg;
  const Camera in_ship = camera.InShip();  // Eq. (7-1): P = K R [I | -T] in ship coordinates
  out->resize(static_cast<Eigen::Index>(2 * ship_m.size()));
  for (size_t i = 0; i < ship_m.size(); ++i) {
    const std::optional<Eigen::Vector2d> px = in_ship.Project(ship_m[i]);
    if (!px) return false;
    out->segment<2>(static_cast<Eigen::Index>(2 * i)) = *px;
  }
  return true;
}

bool Jacobian(const RigCamera& camera, const Eigen::Vector3d& phi_deg,
              const std::vector<Eigen::Vector3d>& ship_m, Eigen::MatrixXd* jac) {
  jac->resize(static_cast<Eigen::Index>(2 * ship_m.size()), 3);
  Eigen::VectorXd plus, minus;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = kStepDeg * Eigen::Vector3d::Unit(k);
    if (!ProjectAll(camera, phi_deg + step, ship_m, &plus) ||
        !ProjectAll(camera, phi_deg - step, ship_m, &minus)) {
      return false;
    }
    jac->col(k) = (plus - minus) / (2.0 * kStepDeg);
  }
  return true;
}

double SmallestSensitivity(const Eigen::MatrixXd& jac) {
  const Eigen::Matrix3d jtj = jac.transpose() * jac;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(jtj);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
}

}  // namespace

std::vector<double> ReprojectionResiduals(const RigCamera& camera,
                                          const std::vector<Eigen::Vector3d>& ship_m,
                                          const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<double> residuals;
  const Camera in_ship = camera.InShip();
  for (size_t i = 0; i < ship_m.size(); ++i) {
    const std::optional<Eigen::Vector2d> px = in_ship.Project(ship_m[i]);
    residuals.push_back(px ? (*px - pixels[i]).norm() : std::numeric_limits<double>::infinity());
  }
  return residuals;
}

double RotationSensitivity(const RigCamera& camera, const std::vector<Eigen::Vector3d>& ship_m) {
  Eigen::MatrixXd jac;
  if (ship_m.empty() || !Jacobian(camera, camera.phi_deg, ship_m, &jac)) return 0.0;
  return SmallestSensitivity(jac);
}

RotationFit FitCameraRotation(const RigCamera& camera, const std::vector<Eigen::Vector3d>& ship_m,
                              const std::vector<Eigen::Vector2d>& pixels, int max_iterations) {
  LOOKOUT_CHECK(ship_m.size() == pixels.size()) << "hull points and pixels differ in number";
  LOOKOUT_CHECK(ship_m.size() >= 2) << "a camera's rotation needs at least two hull points";
  RotationFit fit;
  Eigen::VectorXd observed(static_cast<Eigen::Index>(2 * pixels.size()));
  for (size_t i = 0; i < pixels.size(); ++i)
    observed.segment<2>(static_cast<Eigen::Index>(2 * i)) = pixels[i];
  Eigen::Vector3d phi = camera.phi_deg;
  Eigen::VectorXd projected;
  if (!ProjectAll(camera, phi, ship_m, &projected)) return fit;
  double cost = (projected - observed).squaredNorm();
  Eigen::MatrixXd jac;
  bool converged = false;
  for (int it = 0; it < max_iterations && !converged; ++it) {
    if (!Jacobian(camera, phi, ship_m, &jac)) return fit;
    const Eigen::Vector3d delta =
        (jac.transpose() * jac).ldlt().solve(jac.transpose() * (observed - projected));
    if (!delta.allFinite()) return fit;
    // Halve the step until the cost does not grow (the problem is nearly linear: rarely needed).
    double scale = 1.0;
    for (int k = 0; k < 10; ++k, scale *= 0.5) {
      Eigen::VectorXd trial;
      if (ProjectAll(camera, phi + scale * delta, ship_m, &trial) &&
          (trial - observed).squaredNorm() <= cost * (1.0 + 1e-12) + 1e-18) {
        phi += scale * delta;
        projected = trial;
        cost = (trial - observed).squaredNorm();
        break;
      }
    }
    converged = (scale * delta).cwiseAbs().maxCoeff() < 1e-9;
  }
  if (!Jacobian(camera, phi, ship_m, &jac)) return fit;
  fit.min_sensitivity_px_per_deg = SmallestSensitivity(jac);
  fit.phi_deg = phi;
  RigCamera fitted = camera;
  fitted.phi_deg = phi;
  fit.residual_px = ReprojectionResiduals(fitted, ship_m, pixels);
  fit.rms_px = std::sqrt(cost / static_cast<double>(pixels.size()));
  fit.ok = fit.min_sensitivity_px_per_deg > 1e-3;
  return fit;
}

}  // namespace lookout
