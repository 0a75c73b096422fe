#pragma once

// Vectors of independent random draws in a fixed order. The arguments of one call are evaluated
// in an unspecified order (gcc: right to left, clang: left to right), so
// `Eigen::Vector3d(d(rng), d(rng), d(rng))` gives one seed two different vectors, a simulated
// scene two versions and a test two outcomes, by compiler. These draw the last coordinate
// first, as gcc did, so that what was made with gcc keeps its numbers.

#include <Eigen/Core>

namespace lookout {

template <typename Distribution, typename Engine>
Eigen::Vector2d DrawVector2(Distribution& distribution, Engine& engine) {
  const double y = distribution(engine);
  const double x = distribution(engine);
  return {x, y};
}

template <typename Distribution, typename Engine>
Eigen::Vector3d DrawVector3(Distribution& distribution, Engine& engine) {
  const double z = distribution(engine);
  const double y = distribution(engine);
  const double x = distribution(engine);
  return {x, y, z};
}

}  // namespace lookout
