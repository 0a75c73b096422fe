// Grouping of cluster tracks into ships and the stereo range error it rests on, on hand-placed
// clusters whose ship each one belongs to is known.
#include "core/track/ship_grouping.h"

#include "core/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "track_fixtures.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::kBaselineM;
using testing::kFocalPx;
using Groups = std::vector<std::vector<int>>;

constexpr double kDegToRad = M_PI / 180.0;

// A cluster `along_m` across the line of sight from bearing `bearing_deg` at `range_m`, of
// half-width `half_width_m`, in the levelled pixels the tracker keeps (u = f x bearing).
ClusterTrack TrackAt(double bearing_deg, double range_m, double along_m = 0.0,
                     double half_width_m = 5.0) {
  const double bearing = bearing_deg * kDegToRad + along_m / range_m;
  ClusterTrack t;
  t.position.u = kFocalPx * bearing;
  t.position.disparity_px = kFocalPx * kBaselineM / range_m;
  t.xz_m = Eigen::Vector2d(range_m * std::sin(bearing), range_m * std::cos(bearing));
  t.half_width = kFocalPx * half_width_m / range_m;
  return t;
}

// All tracks as candidates, groups in a canonical order (the order of groups is unspecified).
Groups Group(const std::vector<ClusterTrack>& tracks, const TrackerOptions& options,
             std::vector<int> candidates = {}) {
  if (candidates.empty()) {
    for (int i = 0; i < static_cast<int>(tracks.size()); ++i) candidates.push_back(i);
  }
  Groups groups = GroupIntoShips(tracks, candidates, kFocalPx, kBaselineM, options);
  std::sort(groups.begin(), groups.end());
  return groups;
}

TEST(StereoRangeSd, MatchesTheDerivativeOfRangeFromDisparity) {
  // Z = f B / d, so dZ/dd = Z^2 / (f B): at 1000 m, 1e6 / (914 x 8.14) x 0.05 = 6.72047 m.
  const double sd = StereoRangeSd(1000.0, kFocalPx, kBaselineM, 0.05);
  EXPECT_NEAR(sd, 6.72047, 1e-5);
  // The same from a central difference of Z(d) over +-0.05 px (second-order error ~5e-5).
  const double fb = kFocalPx * kBaselineM, d = fb / 1000.0;
  EXPECT_NEAR(sd, 0.5 * (fb / (d - 0.05) - fb / (d + 0.05)), 1e-3 * sd);
  // Quadratic in range, linear in the disparity error.
  EXPECT_NEAR(StereoRangeSd(2000.0, kFocalPx, kBaselineM, 0.1), 8.0 * sd, 1e-9);
}

TEST(GroupIntoShips, TwoShipsApart) {
  // Stern, superstructure and bow (20 m gaps) of a ship at 1000 m, bearing -5 deg, and of one
  // at 1800 m, bearing +5 deg: two groups of three.
  const std::vector<ClusterTrack> tracks = {TrackAt(-5, 1000, -30), TrackAt(-5, 1000, 0),
                                            TrackAt(-5, 1000, 30),  TrackAt(5, 1800, -30),
                                            TrackAt(5, 1800, 0),    TrackAt(5, 1800, 30)};
  EXPECT_EQ(Group(tracks, TrackerOptions{}), (Groups{{0, 1, 2}, {3, 4, 5}}));
}

TEST(GroupIntoShips, SameBearingDifferentRangesApart) {
  // Overlapping in the image but 400 m apart in range, far beyond 3 sigma (44 m) + 50 m.
  const std::vector<ClusterTrack> tracks = {TrackAt(2, 1000, 0), TrackAt(2, 1400, 0),
                                            TrackAt(2, 1000, 25), TrackAt(2, 1400, 25)};
  EXPECT_EQ(Group(tracks, TrackerOptions{}), (Groups{{0, 2}, {1, 3}}));
}

TEST(GroupIntoShips, GapAcrossTheLineOfSightDecides) {
  // Two 10 m wide clusters at 1200 m, centres 55 m apart (gap 45 m < 50 m): one ship; centres
  // 65 m apart (gap 55 m): two.
  TrackerOptions options;
  options.group_gap_m = 50.0;
  EXPECT_EQ(Group({TrackAt(0, 1200, 0), TrackAt(0, 1200, 55)}, options), (Groups{{0, 1}}));
  EXPECT_EQ(Group({TrackAt(0, 1200, 0), TrackAt(0, 1200, 65)}, options), (Groups{{0}, {1}}));
}

TEST(GroupIntoShips, RangesAgreeWithinTheStereoError) {
  // Touching clusters, gap 5 m. Tolerance 3 hypot(sd1, sd2) + 5 m with sd from Eq. (4-8) at
  // 0.05 px: 1000 vs 1030 m -> 3 x 9.798 + 5 = 34.4 m > 30 m, together; 1000 vs 1045 m ->
  // 3 x 9.951 + 5 = 34.9 m < 45 m, apart.
  TrackerOptions options;
  options.group_gap_m = 5.0;
  options.group_range_sigmas = 3.0;
  options.group_disparity_sd_px = 0.05;
  EXPECT_EQ(Group({TrackAt(0, 1000, 0), TrackAt(0, 1030, 10)}, options), (Groups{{0, 1}}));
  EXPECT_EQ(Group({TrackAt(0, 1000, 0), TrackAt(0, 1045, 10)}, options), (Groups{{0}, {1}}));
  // Twice the disparity error doubles the sigma term: 1045 m then joins (3 x 19.9 + 5 m).
  options.group_disparity_sd_px = 0.1;
  EXPECT_EQ(Group({TrackAt(0, 1000, 0), TrackAt(0, 1045, 10)}, options), (Groups{{0, 1}}));
}

TEST(GroupIntoShips, ChainsJoinBowAndSternThroughTheMiddle) {
  // Stern and bow 120 m apart (gap 110 m) are one ship through the superstructure between
  // them (gaps 50 m), and two without it.
  TrackerOptions options;
  options.group_gap_m = 52.0;
  EXPECT_EQ(Group({TrackAt(3, 900, -60), TrackAt(3, 900, 60), TrackAt(3, 900, 0)}, options),
            (Groups{{0, 1, 2}}));
  EXPECT_EQ(Group({TrackAt(3, 900, -60), TrackAt(3, 900, 60)}, options), (Groups{{0}, {1}}));
}

TEST(GroupIntoShips, WideClusterReachesPastNarrowNeighbours) {
  // A 300 m hull (half-width 150 m) centred 160 m from a narrow cluster still touches it (gap
  // 5 m), though a narrow cluster of another ship (at 2000 m) lies between them in the image.
  const std::vector<ClusterTrack> tracks = {TrackAt(0, 1000, 0, 5), TrackAt(0, 2000, 140, 5),
                                            TrackAt(0, 1000, 160, 150)};
  EXPECT_EQ(Group(tracks, TrackerOptions{}), (Groups{{0, 2}, {1}}));
}

TEST(GroupIntoShips, GroupsOnlyCandidatesByTrackIndex) {
  // Tracks 1 and 4 (gap 20 m) are one ship, 3 another. 0 and 4 (gap 60 m) are one ship only
  // through 1, so without 1 among the candidates they stay apart; 2 never appears.
  const std::vector<ClusterTrack> tracks = {TrackAt(0, 1000, -40), TrackAt(0, 1000, 0),
                                            TrackAt(0, 1000, 40), TrackAt(10, 700, 0),
                                            TrackAt(0, 1000, 30)};
  EXPECT_EQ(Group(tracks, TrackerOptions{}, {4, 1, 3}), (Groups{{1, 4}, {3}}));
  EXPECT_EQ(Group(tracks, TrackerOptions{}, {4, 0, 3}), (Groups{{0}, {3}, {4}}));
  EXPECT_EQ(Group(tracks, TrackerOptions{}, {4, 0, 1, 3}), (Groups{{0, 1, 4}, {3}}));
}

}  // namespace
}  // namespace lookout
