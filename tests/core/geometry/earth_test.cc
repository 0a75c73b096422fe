#include "core/geometry/earth.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(Earth, DipAndDistanceOfTheHorizon) {
  // 20 m: the horizon lies about 16 km off and 0.144 deg below the horizontal.
  EXPECT_NEAR(HorizonDistanceM(20.0), std::sqrt(2.0 * kEarthRadiusM * 20.0), 2.0);
  EXPECT_NEAR(HorizonDipRad(20.0) * 180.0 / M_PI, 0.1436, 5e-4);
}

TEST(Earth, RayAtTheDipGrazesTheSea) {
  const Eigen::Vector3d eye(0.0, 20.0, 0.0);
  const double dip = HorizonDipRad(20.0);
  const Eigen::Vector3d below(0.0, -std::sin(dip + 1e-8), std::cos(dip + 1e-8));
  const Eigen::Vector3d above(0.0, -std::sin(dip - 1e-8), std::cos(dip - 1e-8));
  const std::optional<double> t = IntersectSea(eye, below);
  ASSERT_TRUE(t.has_value());
  // 1e-8 rad below the tangent the ray sags 0.16 mm: it meets the sea ~45 m short of it.
  EXPECT_NEAR(*t, HorizonDistanceM(20.0), 100.0);
  EXPECT_FALSE(IntersectSea(eye, above).has_value());
  EXPECT_NEAR((eye + *t * below - EarthCenterWorld()).norm(), kEarthRadiusM, 1e-6);
}

TEST(Earth, HiddenHeightBeyondTheHorizon) {
  EXPECT_EQ(HiddenHeightM(20.0, 10000.0), 0.0);
  // Beyond the horizon by d: hidden height ~ d^2 / (2 R).
  const double d = 14000.0;
  EXPECT_NEAR(HiddenHeightM(20.0, HorizonDistanceM(20.0) + d), d * d / (2 * kEarthRadiusM), 0.01);
}

TEST(Earth, SeaSurfacePointLiesOnTheSphere) {
  const Eigen::Vector3d p = SeaSurfacePoint(1500.0, 2500.0);
  EXPECT_NEAR((p - EarthCenterWorld()).norm(), kEarthRadiusM, 1e-6);
  EXPECT_NEAR(p.y(), -(1500.0 * 1500.0 + 2500.0 * 2500.0) / (2 * kEarthRadiusM), 1e-4);
}

}  // namespace
}  // namespace lookout
