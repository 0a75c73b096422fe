#include "core/track/clustering.h"

#include "core/track/tracker.h"

#include "track_fixtures.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::kFocalPx;
using testing::PointAt;

TEST(ClusterPoints, NearbyPointsMergeIntoTheirRunningMean) {
  // Fig. 6-2: three points within the thresholds form one cluster at their mean.
  const std::vector<MeasuredPoint> points = {
      PointAt(0.0, 5.0, 1000.0, 1), PointAt(1.0, 6.0, 1000.0, 1), PointAt(2.0, 7.0, 1000.0, 1)};
  const auto clusters = ClusterPoints(points, kFocalPx, ClusterOptions{});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cluster.points, 3);
  EXPECT_NEAR(clusters[0].cluster.world_m.x(), 1.0, 1e-9);
  EXPECT_NEAR(clusters[0].levelled.u, kFocalPx * std::atan2(1.0, 1000.0), 0.05);
  EXPECT_NEAR(clusters[0].cluster.disparity_px, kFocalPx * testing::kBaselineM / 1000.0, 1e-4);
}

TEST(ClusterPoints, GlareMatchesCountASixteenthOfAPlainOne) {
  // Two plain points at 1000 m and two glare-cost ones at 1010 m: the mean is weighted by
  // inverse variance, the glare points being four times less precise in disparity.
  std::vector<MeasuredPoint> points = {PointAt(0.0, 5.0, 1000.0, 1), PointAt(1.0, 5.0, 1000.0, 1),
                                       PointAt(0.0, 6.0, 1010.0, 1), PointAt(1.0, 6.0, 1010.0, 1)};
  points[2].match.glare = points[3].match.glare = true;
  const auto clusters = ClusterPoints(points, kFocalPx, ClusterOptions{});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].cluster.world_m.z(), (2 * 1000.0 + 2 * 1010.0 / 16) / (2 + 2.0 / 16),
              1e-6);
  // Glare points alone place their cluster as they are.
  const std::vector<MeasuredPoint> glare_only(points.begin() + 2, points.end());
  EXPECT_NEAR(ClusterPoints(glare_only, kFocalPx, ClusterOptions{}).at(0).cluster.world_m.z(),
              1010.0, 1e-6);
}

TEST(ClusterPoints, SplitsByDistanceDisparityAndPolarity) {
  ClusterOptions options;
  options.min_points = 1;
  const std::vector<MeasuredPoint> points = {
      PointAt(0.0, 5.0, 1000.0, 1),
      PointAt(100.0, 5.0, 1000.0, 1),  // 91 px to the right: another cluster
      PointAt(0.0, 5.0, 700.0, 1),     // same bearing, nearer: disparity 10.6 vs 7.4 px
      PointAt(0.5, 5.0, 1000.0, -1),   // beside the first but the other polarity (ch. 6.4)
  };
  EXPECT_EQ(ClusterPoints(points, kFocalPx, options).size(), 4u);
  options.split_polarity = false;
  EXPECT_EQ(ClusterPoints(points, kFocalPx, options).size(), 3u);
}

TEST(ClusterPoints, DropsClustersBelowMinPoints) {
  ClusterOptions options;
  options.min_points = 2;
  const std::vector<MeasuredPoint> points = {
      PointAt(0.0, 5.0, 1000.0, 1), PointAt(0.5, 5.5, 1000.0, 1), PointAt(200.0, 5.0, 1000.0, 1)};
  const auto clusters = ClusterPoints(points, kFocalPx, options);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cluster.points, 2);
}

TEST(ClusterPoints, LevelledCoordinatesIgnoreRoll) {
  // The same world points give the same levelled place whatever the picture did.
  const MeasuredPoint a = PointAt(50.0, 8.0, 1500.0, 1);
  MeasuredPoint rolled = a;
  rolled.left_px += Eigen::Vector2d(30.0, -45.0);  // where a 3 deg roll moved it in the image
  EXPECT_DOUBLE_EQ(Level(a, kFocalPx).u, Level(rolled, kFocalPx).u);
  EXPECT_DOUBLE_EQ(Level(a, kFocalPx).v, Level(rolled, kFocalPx).v);
}

}  // namespace
}  // namespace lookout
