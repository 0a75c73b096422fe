#include "core/geometry/triangulation.h"

#include "core/geometry/camera.h"
#include "core/geometry/rotation.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(TriangulateLinear, RecoversAPointFromTwoGeneralCameras) {
  // Eq. (2-22) with two toed-in, rolled cameras 12 m apart.
  const Intrinsics in = Intrinsics::FromHfov(1920, 1080, 30.0);
  const Camera left(in, {}, RotXYZ(0.01, 0.02, -0.015) * kYFlip, Eigen::Vector3d(-6, 18, 0));
  const Camera right(in, {}, RotXYZ(-0.005, -0.03, 0.02) * kYFlip, Eigen::Vector3d(6, 18.3, 0.4));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-150, 4, 900), Eigen::Vector3d(300, -3, 2500)}) {
    const Eigen::Vector3d x = TriangulateLinear(right.ProjectionMatrix(), *right.Project(p),
                                                left.ProjectionMatrix(), *left.Project(p));
    EXPECT_LT((x - p).norm(), 1e-6 * p.norm());
  }
}

TEST(TriangulateStandard, IsEq35AndAgreesWithEq222OnRectifiedInput) {
  // Standard configuration: parallel cameras at -B/2 and +B/2 on x, unit focal length.
  const double b = 8.14;
  const Eigen::Vector3d p(-120.0, 6.5, 1400.0);
  const Eigen::Vector2d nl((p.x() + b / 2) / p.z(), p.y() / p.z());
  const Eigen::Vector2d nr((p.x() - b / 2) / p.z(), p.y() / p.z());
  const Eigen::Vector3d standard = TriangulateStandard(nl, nr, b);
  EXPECT_LT((standard - p).norm(), 1e-9);
  Intrinsics unit;
  unit.alpha_u = unit.alpha_v = 1.0;
  unit.width_px = unit.height_px = 1;
  // Camera frame = this frame (same handedness): R = I.
  const Camera left(unit, {}, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-b / 2, 0, 0));
  const Camera right(unit, {}, Eigen::Matrix3d::Identity(), Eigen::Vector3d(b / 2, 0, 0));
  const Eigen::Vector3d linear =
      TriangulateLinear(right.ProjectionMatrix(), nr, left.ProjectionMatrix(), nl);
  EXPECT_LT((linear - standard).norm(), 1e-9);
}

TEST(NormalizePoint, IsEq33) {
  const Eigen::Matrix3d r = RotXYZ(0.02, -0.01, 0.03);
  const Eigen::Vector2d xy(0.1, -0.05);
  const double den = r(2, 0) * xy.x() + r(2, 1) * xy.y() + r(2, 2);
  const Eigen::Vector2d expected((r(0, 0) * xy.x() + r(0, 1) * xy.y() + r(0, 2)) / den,
                                 (r(1, 0) * xy.x() + r(1, 1) * xy.y() + r(1, 2)) / den);
  EXPECT_LT((NormalizePoint(r, xy) - expected).norm(), 1e-15);
}

}  // namespace
}  // namespace lookout
