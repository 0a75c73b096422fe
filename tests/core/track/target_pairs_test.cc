#include "core/track/target_pairs.h"

#include "core/track/tracker.h"

#include <random>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// Separations of two targets at 10 fps over `seconds`: `along_m` apart in range, `across_m`
// across, drifting apart across at `drift_mps`, each frame's range difference with noise of
// `noise_m` s.d. (the within-frame stereo error), extents of a hull `extent_m` wide.
std::deque<PairSample> History(double along_m, double across_m, double drift_mps, double noise_m,
                               double extent_m, double seconds) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::deque<PairSample> h;
  for (int f = 0; f <= static_cast<int>(seconds * 10.0); ++f) {
    PairSample s;
    s.time_s = 0.1 * f;
    s.along_m = along_m + noise(rng);
    s.across_m = across_m + drift_mps * s.time_s + 0.1 * noise(rng);
    s.extent_m = extent_m;
    s.gap_m = std::abs(across_m) - 0.5 * extent_m;
    h.push_back(s);
  }
  return h;
}

// At 2 km on the dissertation's rig, two clusters of one frame differ in range by ~38 m s.d.
constexpr double kPairSdM = 38.0;

TEST(JudgePair, BowAndSternOfOneHullAreOneShip) {
  // 400 m VLCC broadside: its bow and its bridge 300 m apart across, at one range.
  const auto h = History(0.0, 300.0, 0.0, kPairSdM, 380.0, 2.0);
  const PairJudgement j = JudgePair(h, 2.0, kPairSdM, {}, TrackerOptions{});
  EXPECT_TRUE(j.one_ship);
  EXPECT_LT(std::abs(j.along_mean_m), j.along_limit_m);
}

TEST(JudgePair, TwoShipsOnOneBearing185mApartInRangeStayTwo) {
  // dense_traffic's overtaking pair: 0.1 NM beyond, overlapping in the image.
  const auto h = History(185.0, 60.0, 0.0, kPairSdM, 250.0, 2.0);
  const PairJudgement j = JudgePair(h, 2.0, kPairSdM, {}, TrackerOptions{});
  EXPECT_FALSE(j.one_ship);
  EXPECT_GT(j.along_mean_m, j.along_limit_m);
}

TEST(JudgePair, ShipsDriftingApartAcrossStayTwo) {
  // At one range, 150 m apart, one overtaking the other at 3 m/s: judged over 8 s.
  const auto h = History(0.0, 150.0, 3.0, kPairSdM, 250.0, 8.0);
  EXPECT_FALSE(JudgePair(h, 8.0, kPairSdM, {}, TrackerOptions{}).one_ship);
}

TEST(JudgePair, TooShortOrTooLongForOneHullIsNotJudgedOne) {
  TrackerOptions o;
  // Measured together for 0.4 s only.
  EXPECT_FALSE(
      JudgePair(History(0.0, 200.0, 0.0, kPairSdM, 300.0, 0.4), 0.4, kPairSdM, {}, o).one_ship);
  // Together wider than any ship.
  EXPECT_FALSE(
      JudgePair(History(0.0, 400.0, 0.0, kPairSdM, 500.0, 2.0), 2.0, kPairSdM, {}, o).one_ship);
}

TEST(JudgePair, EndOnAspectAllowsTheHullAlongTheLineOfSight) {
  // A 350 m ship we overtake, seen 20 deg off its stern: parts 280 m apart in range, 100 m
  // across. Broadside it could not be; at that aspect it is.
  const auto h = History(280.0, 100.0, 0.0, 20.0, 150.0, 2.0);
  EXPECT_FALSE(JudgePair(h, 2.0, 20.0, {}, TrackerOptions{}).one_ship);
  HullAspect end_on;
  end_on.along_per_across = 1.0 / std::tan(20.0 * M_PI / 180.0);
  end_on.along_max_m = 400.0 * std::cos(20.0 * M_PI / 180.0);
  EXPECT_TRUE(JudgePair(h, 2.0, 20.0, end_on, TrackerOptions{}).one_ship);
}

TEST(TargetPairs, StoresUnderTheSmallerNumberAndForgets) {
  TargetPairs pairs;
  PairSample s;
  s.time_s = 1.0;
  s.along_m = 10.0;
  pairs.Add(7, 3, s);
  ASSERT_NE(pairs.Find(3, 7), nullptr);
  EXPECT_DOUBLE_EQ(pairs.Find(3, 7)->front().along_m, -10.0);  // 7 less 3, turned round
  pairs.Forget(1.0 + TargetPairs::kPairMemoryS + 0.1);
  EXPECT_EQ(pairs.Find(3, 7), nullptr);
  pairs.Add(3, 7, s);
  pairs.Remove(7);
  EXPECT_EQ(pairs.Find(3, 7), nullptr);
}

}  // namespace
}  // namespace lookout
