#include "core/geometry/rotation.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(Rotation, ElementaryMatricesArePrintedEq29) {
  const double t = 0.3, c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d rz;
  rz << c, s, 0, -s, c, 0, 0, 0, 1;
  EXPECT_LT((RotZ(t) - rz).norm(), 1e-15);
  EXPECT_LT((RotXYZ(0.1, 0.2, 0.3) - RotX(0.1) * RotY(0.2) * RotZ(0.3)).norm(), 1e-15);
}

TEST(Rotation, PositiveRollPutsStarboardDown) {
  const Eigen::Vector3d starboard = WorldFromShip({10.0, 0.0}) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(starboard.y(), -std::sin(DegToRad(10.0)), 1e-12);
}

TEST(Rotation, PositivePitchPutsBowUp) {
  const Eigen::Vector3d bow = WorldFromShip({0.0, 5.0}) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(bow.y(), std::sin(DegToRad(5.0)), 1e-12);
}

TEST(Rotation, RollThenPitchIsEq219) {
  // R_S = Rz(θZ) Rx(θX), in the dissertation's Y-down frame.
  const Attitude a{7.0, -3.0};
  const Eigen::Matrix3d expected = RotZ(DegToRad(7.0)) * RotX(DegToRad(-3.0));
  EXPECT_LT((kYFlip * ShipFromWorld(a) * kYFlip - expected).norm(), 1e-15);
  EXPECT_LT((ShipFromWorld(a) * WorldFromShip(a) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(Rotation, LevelCameraLooksAheadWithImageDownBeingWorldDown) {
  const Eigen::Matrix3d r = CameraFromShip(Eigen::Vector3d::Zero());
  EXPECT_LT((r * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((r * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(Rotation, PhiRoundTrip) {
  const Eigen::Vector3d phi(0.7, -2.1, 1.3);
  EXPECT_LT((PhiFromCameraFromShip(CameraFromShip(phi)) - phi).norm(), 1e-12);
}

}  // namespace
}  // namespace lookout
