#include "core/live/stereo_pairer.h"

#include <algorithm>
#include <cmath>

namespace lookout {
namespace {

constexpr size_t kRecent = 50;  // pairs and periods the medians are taken over
constexpr double kDefaultTolerance_s = 0.05;

void Remember(std::deque<double>* recent, double value) {
  recent->push_back(value);
  if (recent->size() > kRecent) recent->pop_front();
}

}  // namespace

double Median(std::deque<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

StereoPairer::StereoPairer(double tolerance_s, size_t max_queued)
    : tolerance_s_(tolerance_s), max_queued_(std::max<size_t>(max_queued, 1)) {}

void StereoPairer::Push(Side side, TimedImage image) {
  const int s = static_cast<int>(side);
  if (last_time_[s] >= 0.0 && image.time_s > last_time_[s]) {
    Remember(&recent_periods_[s], image.time_s - last_time_[s]);
  }
  last_time_[s] = image.time_s;
  queued_[s].push_back(std::move(image));
  // The other camera is silent: keep only the newest few instead of a growing backlog.
  while (queued_[s].size() > max_queued_) {
    queued_[s].pop_front();
    ++stats_.unpaired[s];
  }
  Match();
}

double StereoPairer::Tolerance() const {
  if (tolerance_s_ > 0.0) return tolerance_s_;
  if (!PeriodsMeasured()) return kDefaultTolerance_s;
  return 0.5 * std::min(Median(recent_periods_[0]), Median(recent_periods_[1]));
}

bool StereoPairer::PeriodsMeasured() const {
  return recent_periods_[0].size() >= 3 && recent_periods_[1].size() >= 3;
}

void StereoPairer::Match() {
  // Until both frame periods are measured a pair could be a frame apart (the 50 ms default is
  // a whole period at 20 fps, as when one camera opened late and missed its first image): the
  // images wait, and are paired once half the period is known.
  if (tolerance_s_ <= 0.0 && !PeriodsMeasured()) return;
  const double tolerance = Tolerance();
  auto& left = queued_[0];
  auto& right = queued_[1];
  while (!left.empty() && !right.empty()) {
    const double offset = right.front().time_s - left.front().time_s;
    if (std::abs(offset) <= tolerance) {
      Remember(&recent_offsets_, offset);
      pairs_.emplace_back(std::move(left.front()), std::move(right.front()));
      left.pop_front();
      right.pop_front();
      ++stats_.pairs;
    } else if (offset > 0.0) {
      left.pop_front();
      ++stats_.unpaired[0];
    } else {
      right.pop_front();
      ++stats_.unpaired[1];
    }
  }
}

std::optional<std::pair<TimedImage, TimedImage>> StereoPairer::Pop() {
  if (pairs_.empty()) return std::nullopt;
  auto pair = std::move(pairs_.front());
  pairs_.pop_front();
  return pair;
}

void StereoPairer::Clear(Side side) {
  const int s = static_cast<int>(side);
  stats_.unpaired[s] += static_cast<int64_t>(queued_[s].size());
  queued_[s].clear();
  recent_periods_[s].clear();
  last_time_[s] = -1.0;
}

PairingStats StereoPairer::stats() const {
  PairingStats stats = stats_;
  stats.offset_s = Median(recent_offsets_);
  std::deque<double> deviations;
  for (double offset : recent_offsets_) deviations.push_back(std::abs(offset - stats.offset_s));
  stats.offset_spread_s = Median(deviations);
  for (int s = 0; s < 2; ++s) stats.period_s[s] = Median(recent_periods_[s]);
  stats.tolerance_s = Tolerance();
  return stats;
}

}  // namespace lookout
