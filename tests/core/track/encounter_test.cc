#include "core/track/encounter.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(ComputeEncounter, HeadOnCollisionCourse) {
  const Encounter e = ComputeEncounter({0, 2000}, {0, -10});
  EXPECT_NEAR(e.cpa_m, 0.0, 1e-9);
  EXPECT_NEAR(e.tcpa_s, 200.0, 1e-9);
  EXPECT_TRUE(std::isnan(e.bct_s));  // never crosses the heading line: it is on it
}

TEST(ComputeEncounter, CrossingFromStarboardPassesAhead) {
  // 1000 m to starboard, 2000 m ahead, moving to port at 5 m/s and closing at 5 m/s.
  const Encounter e = ComputeEncounter({1000, 2000}, {-5, -5});
  // Relative track z = x + 1000: closest to the origin at (-500, 500), distance 707 m.
  EXPECT_NEAR(e.cpa_m, 500.0 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(e.tcpa_s, 300.0, 1e-6);
  EXPECT_NEAR(e.bct_s, 200.0, 1e-9);  // x = 0 at t = 200 s
  EXPECT_NEAR(e.bcr_m, 1000.0, 1e-9);
}

TEST(ComputeEncounter, OpeningTargetHasNegativeTcpa) {
  const Encounter e = ComputeEncounter({300, 400}, {3, 4});
  EXPECT_LT(e.tcpa_s, 0.0);
  EXPECT_NEAR(e.cpa_m, 0.0, 1e-9);  // the closest point was behind us in time
}

TEST(ComputeEncounter, TargetMovingWithUsKeepsItsRange) {
  const Encounter e = ComputeEncounter({300, 400}, {0, 0});
  EXPECT_NEAR(e.cpa_m, 500.0, 1e-12);
  EXPECT_EQ(e.tcpa_s, 0.0);
  EXPECT_TRUE(std::isnan(e.bcr_m));
}

}  // namespace
}  // namespace lookout
