#include "core/util/random_draws.h"

#include <random>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// A "distribution" that returns 0, 1, 2, ... shows the order of the draws.
struct Counter {
  double next = 0.0;
  double operator()(std::mt19937&) { return next++; }
};

TEST(RandomDraws, LastCoordinateFirstWhateverTheCompiler) {
  std::mt19937 rng(1);
  Counter counter;
  EXPECT_EQ(DrawVector2(counter, rng), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(DrawVector3(counter, rng), Eigen::Vector3d(4.0, 3.0, 2.0));
}

TEST(RandomDraws, OneSeedGivesOneVector) {
  std::mt19937 a(7), b(7);
  std::normal_distribution<double> da(0.0, 1.0), db(0.0, 1.0);
  const double z = db(b), y = db(b), x = db(b);
  EXPECT_EQ(DrawVector3(da, a), Eigen::Vector3d(x, y, z));
}

}  // namespace
}  // namespace lookout
