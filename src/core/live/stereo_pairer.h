#pragma once

#include "core/geometry/rig.h"
#include "core/live/timed_image.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace lookout {

struct PairingStats {
  int64_t pairs = 0;
  int64_t unpaired[2] = {0, 0};     // dropped images, by Side: no partner within the tolerance
  double offset_s = 0.0;            // median of right - left capture time over recent pairs
  double offset_spread_s = 0.0;     // median absolute deviation of that offset (jitter)
  double period_s[2] = {0.0, 0.0};  // median frame period of each stream, 0 until measured
  double tolerance_s = 0.0;         // the tolerance in use
};

// Pairs left and right images by capture time (issue 8): the oldest image of each stream is
// paired with the other's oldest when their times differ by at most the tolerance; otherwise
// the earlier one can never be paired (later partners only come later) and is dropped. With
// a tolerance of half a frame period at most one partner is in reach, so the greedy choice is
// the right one.
class StereoPairer {
 public:
  // `tolerance_s` <= 0: half the shorter measured frame period; no pair is made until there
  // are three periods of each stream to measure (the images wait; stats show 50 ms).
  explicit StereoPairer(double tolerance_s = 0.0, size_t max_queued = 8);

  void Push(Side side, TimedImage image);
  // The next pair (left, right), oldest first.
  std::optional<std::pair<TimedImage, TimedImage>> Pop();
  // Forgets what is queued for `side` (its camera was lost: its old images are stale).
  void Clear(Side side);
  PairingStats stats() const;

 private:
  void Match();
  bool PeriodsMeasured() const;
  double Tolerance() const;

  double tolerance_s_;
  size_t max_queued_;
  std::deque<TimedImage> queued_[2];
  std::deque<std::pair<TimedImage, TimedImage>> pairs_;
  std::deque<double> recent_offsets_;
  std::deque<double> recent_periods_[2];
  double last_time_[2] = {-1.0, -1.0};
  PairingStats stats_;
};

// Median of `values` (0 when empty).
double Median(std::deque<double> values);

}  // namespace lookout
