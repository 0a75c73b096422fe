#include "core/geometry/camera.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

Intrinsics TestIntrinsics() {
  Intrinsics in;
  in.alpha_u = 1210.5;
  in.alpha_v = 1187.25;
  in.beta = 3.5;
  in.u0 = 962.3;
  in.v0 = 531.8;
  in.width_px = 1920;
  in.height_px = 1080;
  return in;
}

TEST(Intrinsics, FromHfovGivesTheFieldOfView) {
  const Intrinsics in = Intrinsics::FromHfov(720, 480, 43.0);
  EXPECT_NEAR(in.HfovDeg(), 43.0, 1e-12);
  EXPECT_NEAR(in.alpha_u, 360.0 / std::tan(DegToRad(21.5)), 1e-9);
  EXPECT_DOUBLE_EQ(in.u0, 359.5);
  EXPECT_DOUBLE_EQ(in.v0, 239.5);
}

TEST(Intrinsics, CheckNamesTheBadField) {
  Intrinsics in = TestIntrinsics();
  in.alpha_v = -1.0;
  try {
    in.Check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_v"), std::string::npos) << e.what();
  }
}

TEST(Distortion, OpenCVUndistortInvertsDistort) {
  Distortion d{DistortionModel::kOpenCV, -0.21, 0.08, 0.001, -0.0007, -0.01};
  for (double x = -0.6; x <= 0.6; x += 0.15) {
    for (double y = -0.4; y <= 0.4; y += 0.1) {
      const Eigen::Vector2d p(x, y);
      EXPECT_LT((d.Undistort(d.Distort(p)) - p).norm(), 1e-12);
    }
  }
}

TEST(Distortion, RadialCorrectiveIsEq233) {
  // Eq. (2-33): the corrected point is the observed one times (1 + k1 r^2 + k2 r^4).
  Distortion d{DistortionModel::kRadialCorrective, 0.12, -0.03, 0, 0, 0};
  const Eigen::Vector2d observed(0.3, -0.2);
  const double r2 = 0.13;
  const Eigen::Vector2d corrected = observed * (1 + 0.12 * r2 - 0.03 * r2 * r2);
  EXPECT_LT((d.Undistort(observed) - corrected).norm(), 1e-15);
  EXPECT_LT((d.Distort(corrected) - observed).norm(), 1e-12);
}

TEST(Camera, ProjectUnprojectRoundTrip) {
  const Distortion d{DistortionModel::kOpenCV, -0.1, 0.02, 0.0005, 0.0002, 0.0};
  const Eigen::Matrix3d r = RotXYZ(0.02, -0.3, 0.05) * kYFlip;
  const Camera camera(TestIntrinsics(), d, r, Eigen::Vector3d(4.0, 20.0, -1.0));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-300, 5, 1200), Eigen::Vector3d(0, 25, 800),
                                   Eigen::Vector3d(-500, -2, 2000)}) {
    const std::optional<Eigen::Vector2d> px = camera.Project(p);
    ASSERT_TRUE(px.has_value());
    const Eigen::Vector3d ray = camera.Unproject(*px);
    const Eigen::Vector3d expected = (p - camera.center_world()).normalized();
    EXPECT_LT((ray - expected).norm(), 1e-12);
  }
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(4.0, 20.0, -100.0)).has_value());
}

TEST(Camera, ProjectionMatrixIsEq211) {
  const Eigen::Matrix3d r = RotXYZ(0.01, 0.2, -0.03) * kYFlip;
  const Camera camera(TestIntrinsics(), Distortion{}, r, Eigen::Vector3d(-4.07, 20.0, 0.0));
  const Eigen::Matrix<double, 3, 4> p = camera.ProjectionMatrix();
  const Eigen::Vector3d point(120.0, 14.0, 900.0);
  const Eigen::Vector3d h = p * point.homogeneous();
  EXPECT_LT((h.hnormalized() - *camera.Project(point)).norm(), 1e-9);
}

TEST(DecomposeProjection, RecoversKRTFromSyntheticP) {
  // Eq. (2-23) to (2-30) on P = K R [I | -T], skew included; P scaled arbitrarily and negated.
  const Intrinsics in = TestIntrinsics();
  const Eigen::Matrix3d r = RotXYZ(DegToRad(1.5), DegToRad(-12.0), DegToRad(4.0)) * kYFlip;
  const Eigen::Vector3d t(-4.07, 20.0, 1.5);
  const Camera camera(in, Distortion{}, r, t);
  for (double scale : {1.0, -3.7e-4, 250.0}) {
    const ProjectionParts parts = DecomposeProjection(scale * camera.ProjectionMatrix());
    EXPECT_NEAR(parts.intrinsics.alpha_u, in.alpha_u, 1e-9);
    EXPECT_NEAR(parts.intrinsics.alpha_v, in.alpha_v, 1e-9);
    EXPECT_NEAR(parts.intrinsics.beta, in.beta, 1e-9);
    EXPECT_NEAR(parts.intrinsics.u0, in.u0, 1e-9);
    EXPECT_NEAR(parts.intrinsics.v0, in.v0, 1e-9);
    EXPECT_LT((parts.camera_from_world - r).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((parts.center_world - t).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(DecomposeProjection, RejectsNaN) {
  Eigen::Matrix<double, 3, 4> p = Eigen::Matrix<double, 3, 4>::Identity();
  p(1, 1) = std::nan("");
  EXPECT_THROW(DecomposeProjection(p), Error);
}

}  // namespace
}  // namespace lookout
