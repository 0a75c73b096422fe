// The rotation of a camera to the ship from hull points (Eq. 7-1, 7-2), on exact projections.
#include "core/horizon/hull_rotation.h"

#include "core/util/random_draws.h"

#include <random>

#include <gtest/gtest.h>

namespace lookout {
namespace {

RigCamera TestCamera() {
  RigCamera cam;
  cam.intrinsics = Intrinsics::FromHfov(720, 480, 43.0);
  cam.distortion.model = DistortionModel::kOpenCV;
  cam.distortion.k1 = -0.08;
  cam.distortion.k2 = 0.02;
  cam.position_ship_m = Eigen::Vector3d(-4.07, 20.0, 0.0);
  cam.phi_deg = Eigen::Vector3d(0.3, -0.2, 0.1);
  return cam;
}

const std::vector<Eigen::Vector3d> kPoints = {{-12, 8, 60}, {-4, 10, 55}, {4, 10, 55}, {12, 8, 60}};

std::vector<Eigen::Vector2d> Seen(RigCamera cam, const Eigen::Vector3d& phi_deg) {
  cam.phi_deg = phi_deg;
  std::vector<Eigen::Vector2d> px;
  for (const Eigen::Vector3d& p : kPoints) px.push_back(*cam.InShip().Project(p));
  return px;
}

TEST(FitCameraRotation, RecoversTheTurnExactly) {
  const RigCamera cam = TestCamera();
  std::mt19937 rng(5);
  std::normal_distribution<double> turn(0.0, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d truth = cam.phi_deg + DrawVector3(turn, rng);
    const RotationFit fit = FitCameraRotation(cam, kPoints, Seen(cam, truth));
    ASSERT_TRUE(fit.ok);
    EXPECT_LT((fit.phi_deg - truth).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT(fit.rms_px, 1e-6);
  }
}

TEST(FitCameraRotation, TwoPointsSuffice) {
  const RigCamera cam = TestCamera();
  const Eigen::Vector3d truth = cam.phi_deg + Eigen::Vector3d(0.05, -0.04, 0.06);
  const std::vector<Eigen::Vector3d> two = {kPoints[0], kPoints[3]};
  std::vector<Eigen::Vector2d> px = Seen(cam, truth);
  const RotationFit fit = FitCameraRotation(cam, two, {px[0], px[3]});
  ASSERT_TRUE(fit.ok);
  EXPECT_LT((fit.phi_deg - truth).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(FitCameraRotation, SensitivityTellsDegeneratePoints) {
  const RigCamera cam = TestCamera();
  // Spread points fix all three angles by several px per degree...
  EXPECT_GT(RotationSensitivity(cam, kPoints), 1.0);
  // ...two points 2 cm apart do not fix the roll.
  EXPECT_LT(RotationSensitivity(cam, {kPoints[0], kPoints[0] + Eigen::Vector3d(0.02, 0, 0)}), 1.0);
}

}  // namespace
}  // namespace lookout
