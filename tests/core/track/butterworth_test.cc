#include "core/track/butterworth.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// Steady-state amplitude of a sine through the filter.
double Gain(double cutoff_hz, double signal_hz, double rate_hz) {
  Butterworth2 filter(cutoff_hz);
  const double dt = 1.0 / rate_hz;
  double peak = 0.0;
  const int n = static_cast<int>(40.0 / signal_hz * rate_hz);
  filter.Filter(0.0, dt);
  for (int i = 1; i < n; ++i) {
    const double y = filter.Filter(std::sin(2.0 * M_PI * signal_hz * i * dt), dt);
    if (i > n / 2) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

TEST(Butterworth2, MatchesEq411Response) {
  // |G|² = 1 / (1 + (ω/ωc)⁴): at the cut-off 1/√2, an octave above 1/√17, below ~1.
  const double fc = 1.0, rate = 100.0;
  EXPECT_NEAR(Gain(fc, 1.0, rate), 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(Gain(fc, 2.0, rate), 1.0 / std::sqrt(17.0), 0.01);
  EXPECT_NEAR(Gain(fc, 0.25, rate), 1.0 / std::sqrt(1.0 + std::pow(0.25, 4)), 0.01);
}

TEST(Butterworth2, StartsAtRestOnTheFirstSample) {
  Butterworth2 filter(0.5);
  EXPECT_DOUBLE_EQ(filter.Filter(42.0, 0.1), 42.0);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(filter.Filter(42.0, 0.1), 42.0, 1e-9);
}

TEST(Butterworth2, UnitStepSettlesWithButterworthOvershoot) {
  // A 2nd-order Butterworth overshoots a step by 4.3 %.
  Butterworth2 filter(1.0);
  filter.Filter(0.0, 0.001);
  double peak = 0.0, y = 0.0;
  for (int i = 0; i < 5000; ++i) {
    y = filter.Filter(1.0, 0.001);
    peak = std::max(peak, y);
  }
  EXPECT_NEAR(peak, 1.043, 0.003);
  EXPECT_NEAR(y, 1.0, 1e-6);
}

TEST(Butterworth2, OffOrAboveNyquistPassesThrough) {
  Butterworth2 off(0.0);
  EXPECT_DOUBLE_EQ(off.Filter(3.0, 0.1), 3.0);
  EXPECT_DOUBLE_EQ(off.Filter(5.0, 0.1), 5.0);
  Butterworth2 fast(20.0);  // 20 Hz at 10 frames per second
  fast.Filter(1.0, 0.1);
  EXPECT_DOUBLE_EQ(fast.Filter(7.0, 0.1), 7.0);
}

}  // namespace
}  // namespace lookout
