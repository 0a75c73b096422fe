#include "core/track/cluster_tracks.h"

#include "core/track/tracker.h"

#include "track_fixtures.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::kFocalPx;
using testing::PointAt;

std::vector<FrameCluster> Clusters(const std::vector<MeasuredPoint>& points) {
  return ClusterPoints(points, kFocalPx, ClusterOptions{});
}

std::vector<MeasuredPoint> Blob(double x_m, double z_m) {
  return {PointAt(x_m, 5.0, z_m, 1), PointAt(x_m + 0.5, 6.0, z_m, 1), PointAt(x_m, 7.0, z_m, 1)};
}

TEST(ClusterTracks, ConfirmedAfterMHitsAndFollowsMotion) {
  TrackerOptions options;
  options.confirm_hits = 4;
  ClusterTracks tracks;
  int id = 0;
  for (int frame = 0; frame < 6; ++frame) {
    auto clusters = Clusters(Blob(2.0 * frame, 1000.0));  // 1.8 px per frame
    tracks.Update(&clusters, 0.1 * frame, options);
    ASSERT_EQ(tracks.tracks().size(), 1u) << "frame " << frame;
    const ClusterTrack& t = tracks.tracks()[0];
    if (frame == 0) id = t.id;
    EXPECT_EQ(t.id, id);
    EXPECT_EQ(clusters[0].cluster.track_id, id);
    EXPECT_EQ(t.confirmed, frame + 1 >= 4) << "frame " << frame;
  }
}

TEST(ClusterTracks, RemovedAfterKMisses) {
  TrackerOptions options;
  options.max_misses = 3;
  options.candidate_max_misses = 1;
  ClusterTracks tracks;
  std::vector<FrameCluster> none;
  // A candidate goes after candidate_max_misses.
  auto clusters = Clusters(Blob(0.0, 1000.0));
  tracks.Update(&clusters, 0.0, options);
  tracks.Update(&none, 0.1, options);
  EXPECT_TRUE(tracks.tracks().empty());
  // A confirmed cluster after max_misses.
  double t = 1.0;
  for (int i = 0; i < options.confirm_hits; ++i, t += 0.1) {
    clusters = Clusters(Blob(0.0, 1000.0));
    tracks.Update(&clusters, t, options);
  }
  ASSERT_TRUE(tracks.tracks().at(0).confirmed);
  tracks.Update(&none, t, options);
  tracks.Update(&none, t + 0.1, options);
  EXPECT_EQ(tracks.tracks().size(), 1u);  // two misses: kept
  tracks.Update(&none, t + 0.2, options);
  EXPECT_TRUE(tracks.tracks().empty());  // the third removes it
}

TEST(ClusterTracks, FarJumpStartsANewCandidate) {
  // A glitter point 300 m away is out of the gate of the tracked cluster (ch. 6.3 feedback).
  TrackerOptions options;
  ClusterTracks tracks;
  auto first = Clusters(Blob(0.0, 1000.0));
  tracks.Update(&first, 0.0, options);
  auto jumped = Clusters(Blob(0.0, 1300.0));
  tracks.Update(&jumped, 0.1, options);
  ASSERT_EQ(tracks.tracks().size(), 2u);
  EXPECT_NE(jumped[0].cluster.track_id, first[0].cluster.track_id);
}

TEST(ClusterTracks, ButterworthSmoothsTheDisparity) {
  TrackerOptions options;
  options.disparity_cutoff_hz = 0.5;
  ClusterTracks tracks;
  // Disparity alternating +-0.05 px around 7.44 px: the filtered value stays near the mean.
  double worst = 0.0;
  for (int frame = 0; frame < 50; ++frame) {
    auto points = Blob(0.0, 1000.0);
    for (auto& p : points) p.match.disparity_px += frame % 2 ? 0.05f : -0.05f;
    auto clusters = Clusters(points);
    tracks.Update(&clusters, 0.1 * frame, options);
    if (frame > 20)
      worst = std::max(worst, std::abs(tracks.tracks()[0].disparity_filtered - 7.4399));
  }
  EXPECT_LT(worst, 0.005);  // a 5 Hz alternation through a 0.5 Hz cut-off: -40 dB
}

}  // namespace
}  // namespace lookout
