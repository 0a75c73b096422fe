#include "core/live/stereo_pairer.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

TimedImage At(double t, int64_t sequence = 0) {
  TimedImage image;
  image.time_s = t;
  image.sequence = sequence;
  image.image = cv::Mat(2, 2, CV_8UC3);
  return image;
}

// Two 10 fps streams, the right one 30 ms later with 2 ms of jitter: every image pairs with
// its partner, and the offset comes out as 30 ms.
TEST(StereoPairer, PairsByTimeAndMeasuresTheOffset) {
  StereoPairer pairer;  // tolerance: half the measured period
  int pairs = 0;
  for (int k = 0; k < 100; ++k) {
    const double jitter = ((k * 7) % 5 - 2) * 0.001;
    pairer.Push(Side::kLeft, At(0.1 * k, k));
    pairer.Push(Side::kRight, At(0.1 * k + 0.030 + jitter, k));
    while (auto pair = pairer.Pop()) {
      EXPECT_EQ(pair->first.sequence, pair->second.sequence);
      ++pairs;
    }
  }
  const PairingStats stats = pairer.stats();
  EXPECT_EQ(pairs, 100);
  EXPECT_EQ(stats.unpaired[0] + stats.unpaired[1], 0);
  EXPECT_NEAR(stats.offset_s, 0.030, 0.0021);
  EXPECT_NEAR(stats.offset_spread_s, 0.001, 0.0011);
  EXPECT_NEAR(stats.period_s[0], 0.1, 1e-9);
  EXPECT_NEAR(stats.tolerance_s, 0.05, 1e-9);
}

// A right stream that skips every fifth image: the left images without a partner are
// dropped and counted, and no image is paired with the wrong partner.
TEST(StereoPairer, DropsImagesWithoutPartner) {
  StereoPairer pairer(0.02);
  int pairs = 0;
  for (int k = 0; k < 50; ++k) {
    pairer.Push(Side::kLeft, At(0.1 * k, k));
    if (k % 5 != 4) pairer.Push(Side::kRight, At(0.1 * k + 0.005, k));
    while (auto pair = pairer.Pop()) {
      EXPECT_EQ(pair->first.sequence, pair->second.sequence);
      ++pairs;
    }
  }
  // The last left image is still waiting for a partner that might come.
  EXPECT_EQ(pairs, 40);
  EXPECT_EQ(pairer.stats().unpaired[0], 9);
  EXPECT_EQ(pairer.stats().unpaired[1], 0);
}

// Streams at different rates (10 and 15 fps) pair only where they meet within the tolerance.
TEST(StereoPairer, DifferentRatesPairWhereTheyMeet) {
  StereoPairer pairer(0.01);
  int pairs = 0;
  for (int k = 0; k < 30; ++k) {
    pairer.Push(Side::kLeft, At(0.1 * k));
    for (int j = 0; j < 3; ++j) {
      if (k % 2 == 0) pairer.Push(Side::kRight, At(0.1 * k + j / 15.0));
    }
    while (auto pair = pairer.Pop()) {
      EXPECT_LE(std::abs(pair->second.time_s - pair->first.time_s), 0.01);
      ++pairs;
    }
  }
  EXPECT_GE(pairs, 14);  // every 0.2 s both have an image at the same time
}

// Two 20 fps cameras, the right 15 ms behind, and the left one opened late and missed its
// first image: its image 1 is 35 ms after the right's image 0, within the 50 ms a pairer would
// allow before it knows the period, yet a frame apart. No pair is made until the period is
// measured, and then every pair is of one instant.
TEST(StereoPairer, WaitsForTheFramePeriodBeforeTheFirstPair) {
  StereoPairer pairer;
  int pairs = 0;
  for (int k = 0; k < 20; ++k) {
    if (k > 0) pairer.Push(Side::kLeft, At(0.05 * k, k));
    pairer.Push(Side::kRight, At(0.05 * k + 0.015, k));
    while (auto pair = pairer.Pop()) {
      EXPECT_EQ(pair->first.sequence, pair->second.sequence);
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, 19);
  EXPECT_EQ(pairer.stats().unpaired[1], 1);  // the right's image 0, which had no partner
}

// A silent camera: the other one's queue stays bounded.
TEST(StereoPairer, QueueOfOneSideIsBounded) {
  StereoPairer pairer(0.05, 4);
  for (int k = 0; k < 20; ++k) pairer.Push(Side::kLeft, At(0.1 * k));
  EXPECT_EQ(pairer.stats().unpaired[0], 16);
  pairer.Clear(Side::kLeft);
  EXPECT_EQ(pairer.stats().unpaired[0], 20);
  EXPECT_FALSE(pairer.Pop());
}

}  // namespace
}  // namespace lookout
