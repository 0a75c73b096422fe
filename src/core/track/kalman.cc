#include "core/track/kalman.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {

namespace {

// Rotation of (x, z) that adds `by_deg` to the bearing atan2(x, z).
Eigen::Matrix2d BearingRotation(double by_deg) {
  const double a = by_deg * 3.14159265358979323846 / 180.0;
  Eigen::Matrix2d r;
  r << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
  return r;
}

}  // namespace

Eigen::Vector2d TurnBearing(const Eigen::Vector2d& xz, double by_deg) {
  return BearingRotation(by_deg) * xz;
}

void ConstantVelocityKalman::Turn(double bearing_change_deg) {
  if (bearing_change_deg == 0.0) return;
  Matrix4 r = Matrix4::Zero();
  r.topLeftCorner<2, 2>() = r.bottomRightCorner<2, 2>() = BearingRotation(bearing_change_deg);
  x_ = r * x_;
  p_ = r * p_ * r.transpose();
}

void ConstantVelocityKalman::Init(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance,
                                  double velocity_sd_mps, const Eigen::Vector2d& velocity_mps) {
  x_ << xz_m, velocity_mps;
  p_.setZero();
  p_.topLeftCorner<2, 2>() = covariance;
  p_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * velocity_sd_mps * velocity_sd_mps;
}

void ConstantVelocityKalman::Predict(double dt_s, double acceleration_sd_mps2) {
  if (dt_s <= 0.0) return;
  Matrix4 f = Matrix4::Identity();
  f(0, 2) = f(1, 3) = dt_s;
  // Discrete white-noise acceleration: Q = q [dt⁴/4 dt³/2; dt³/2 dt²] per axis.
  const double q = acceleration_sd_mps2 * acceleration_sd_mps2;
  const double dt2 = dt_s * dt_s;
  Matrix4 noise = Matrix4::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    noise(axis, axis) = q * dt2 * dt2 / 4.0;
    noise(axis, axis + 2) = noise(axis + 2, axis) = q * dt2 * dt_s / 2.0;
    noise(axis + 2, axis + 2) = q * dt2;
  }
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + noise;
}

double ConstantVelocityKalman::Mahalanobis2(const Eigen::Vector2d& xz_m,
                                            const Eigen::Matrix2d& covariance) const {
  const Eigen::Vector2d innovation = xz_m - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + covariance;
  return innovation.dot(s.ldlt().solve(innovation));
}

void ConstantVelocityKalman::Update(const Eigen::Vector2d& xz_m,
                                    const Eigen::Matrix2d& covariance) {
  const Eigen::Vector2d innovation = xz_m - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + covariance;
  const Eigen::Matrix<double, 4, 2> gain = p_.leftCols<2>() * s.inverse();
  x_ += gain * innovation;
  // Joseph form keeps P symmetric and positive through long runs.
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1.0;
  const Matrix4 i_kh = Matrix4::Identity() - gain * h;
  p_ = i_kh * p_ * i_kh.transpose() + gain * covariance * gain.transpose();
}

}  // namespace lookout
