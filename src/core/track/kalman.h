#pragma once

#include <Eigen/Core>

namespace lookout {

// Constant-velocity Kalman filter on a target's horizontal position (x, z) with state
// (x, z, vx, vz): the dissertation's future work (ch. 9) in its textbook form. Process noise is
// white acceleration of a given standard deviation (the discrete Wiener model); measurements
// are positions with a full 2x2 covariance, as stereo ranging is far less certain along the
// line of sight than across it.
class ConstantVelocityKalman {
 public:
  using Vector4 = Eigen::Vector4d;
  using Matrix4 = Eigen::Matrix4d;

  // Starts at a measured position with unknown velocity (standard deviation velocity_sd_mps).
  void Init(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance, double velocity_sd_mps);
  void Predict(double dt_s, double acceleration_sd_mps2);
  void Update(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance);
  // Squared Mahalanobis distance of a measurement from the prediction (innovation).
  double Mahalanobis2(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance) const;

  // Moves the position estimate (re-centring a target on its ship), velocity and P kept.
  void ShiftPosition(const Eigen::Vector2d& by_m) { x_.head<2>() += by_m; }

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Vector4& state() const { return x_; }
  const Matrix4& covariance() const { return p_; }

 private:
  Vector4 x_ = Vector4::Zero();
  Matrix4 p_ = Matrix4::Identity();
};

}  // namespace lookout
