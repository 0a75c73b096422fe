#include "core/track/kalman.h"

#include "core/util/random_draws.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(ConstantVelocityKalman, PredictMovesByVelocityAndGrowsUncertainty) {
  ConstantVelocityKalman kf;
  kf.Init(Eigen::Vector2d(10, 20), Eigen::Matrix2d::Identity(), 2.0);
  const double p0 = kf.covariance()(0, 0);
  kf.Predict(5.0, 0.1);
  EXPECT_NEAR(kf.position().x(), 10.0, 1e-12);  // zero initial velocity
  // P_xx = 1 + dt² σv² + q dt⁴/4 = 1 + 25*4 + 0.01*625/4
  EXPECT_NEAR(kf.covariance()(0, 0), p0 + 100.0 + 0.01 * 625.0 / 4.0, 1e-9);
  EXPECT_NEAR(kf.covariance()(0, 2), 5.0 * 4.0 + 0.01 * 125.0 / 2.0, 1e-9);
}

TEST(ConstantVelocityKalman, ScalarUpdateMatchesHandComputedGain) {
  ConstantVelocityKalman kf;
  kf.Init(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 4.0, 1.0);
  kf.Update(Eigen::Vector2d(2, 0), Eigen::Matrix2d::Identity() * 4.0);
  // Equal prior and measurement variance: halfway, variance halved.
  EXPECT_NEAR(kf.position().x(), 1.0, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 0), 2.0, 1e-12);
}

TEST(ConstantVelocityKalman, RecoversConstantVelocityFromNoisyFixes) {
  // A ship at 1500 m crossing at 7 m/s, fixes every 0.1 s with 20 m range noise.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 20.0);
  ConstantVelocityKalman kf;
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 400.0;
  kf.Init(Eigen::Vector2d(-300, 1500), r, 8.0);
  for (int i = 1; i <= 600; ++i) {
    kf.Predict(0.1, 0.01);
    kf.Update(Eigen::Vector2d(-300 + 0.7 * i, 1500) + DrawVector2(noise, rng), r);
  }
  EXPECT_NEAR(kf.velocity().x(), 7.0, 0.15);
  EXPECT_NEAR(kf.velocity().y(), 0.0, 0.15);
  // The filter's own uncertainty is honest: the error is within 3 of its standard deviations.
  EXPECT_LT(std::abs(kf.velocity().x() - 7.0), 3.0 * std::sqrt(kf.covariance()(2, 2)) + 0.02);
}

TEST(ConstantVelocityKalman, MahalanobisOfTheInnovation) {
  ConstantVelocityKalman kf;
  kf.Init(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity(), 1.0);
  EXPECT_NEAR(kf.Mahalanobis2(Eigen::Vector2d(3, 0), Eigen::Matrix2d::Identity() * 3.0), 9.0 / 4.0,
              1e-12);
}

}  // namespace
}  // namespace lookout
