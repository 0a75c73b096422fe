#pragma once

#include <Eigen/Core>

namespace lookout {

// Constant-velocity Kalman filter on a target's horizontal position (x, z) with state
// (x, z, vx, vz): the dissertation's future work (ch. 9) in its textbook form. Process noise is
// white acceleration of a given standard deviation (the discrete Wiener model); measurements
// are positions with a full 2x2 covariance, as stereo ranging is far less certain along the
// line of sight than across it.
// A horizontal vector (x to starboard, z ahead) turned so its bearing grows by `by_deg`.
Eigen::Vector2d TurnBearing(const Eigen::Vector2d& xz, double by_deg);

class ConstantVelocityKalman {
 public:
  using Vector4 = Eigen::Vector4d;
  using Matrix4 = Eigen::Matrix4d;

  // Starts at a measured position with unknown velocity: `velocity_mps` with standard
  // deviation velocity_sd_mps.
  void Init(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance, double velocity_sd_mps,
            const Eigen::Vector2d& velocity_mps = Eigen::Vector2d::Zero());
  void Predict(double dt_s, double acceleration_sd_mps2);
  void Update(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance);
  // Squared Mahalanobis distance of a measurement from the prediction (innovation).
  double Mahalanobis2(const Eigen::Vector2d& xz_m, const Eigen::Matrix2d& covariance) const;

  // Moves the position estimate (re-centring a target on its ship; own ship's own motion, known
  // exactly), velocity and P kept.
  void ShiftPosition(const Eigen::Vector2d& by_m) { x_.head<2>() += by_m; }
  // Adds a known velocity (own ship's, when the state changes between relative and true motion).
  void ShiftVelocity(const Eigen::Vector2d& by_mps) { x_.tail<2>() += by_mps; }
  // The frame turned: every bearing of position and velocity grows by `bearing_change_deg`
  // (clockwise), P with them. Own ship turning to starboard by a degree is -1 here.
  void Turn(double bearing_change_deg);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Vector4& state() const { return x_; }
  const Matrix4& covariance() const { return p_; }

 private:
  Vector4 x_ = Vector4::Zero();
  Matrix4 p_ = Matrix4::Identity();
};

}  // namespace lookout
