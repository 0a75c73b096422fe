#include "core/track/target_pairs.h"

#include "core/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout {
namespace {

constexpr int kMinSamples = 5;
// Of the window, the share the pair must have been measured together over.
constexpr double kMinWindowShare = 0.6;
// Consecutive frames' separations are not independent (the same edges, matched on much the
// same texture): this many count as one in the standard error of their mean.
constexpr double kFramesPerIndependentSample = 3.0;

struct Line {
  double rate = 0.0;
  double rate_se = 0.0;  // infinite with fewer than three samples or no time spread
};

// Least-squares line through (time, value); its slope and the slope's standard error.
template <typename Get>
Line FitLine(const std::deque<PairSample>& h, Get value) {
  Line line;
  line.rate_se = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(h.size());
  if (n < 3) return line;
  double mt = 0.0, mv = 0.0;
  for (const PairSample& s : h) {
    mt += s.time_s;
    mv += value(s);
  }
  mt /= n;
  mv /= n;
  double sxx = 0.0, sxy = 0.0;
  for (const PairSample& s : h) {
    sxx += (s.time_s - mt) * (s.time_s - mt);
    sxy += (s.time_s - mt) * (value(s) - mv);
  }
  if (sxx <= 0.0) return line;
  line.rate = sxy / sxx;
  double ss = 0.0;
  for (const PairSample& s : h) {
    const double r = value(s) - mv - line.rate * (s.time_s - mt);
    ss += r * r;
  }
  const double resid_sd = std::sqrt(ss / (n - 2));
  line.rate_se = resid_sd * std::sqrt(kFramesPerIndependentSample / sxx);
  return line;
}

}  // namespace

PairJudgement JudgePair(const std::deque<PairSample>& history, double time_s,
                        double pair_range_sd_m, const HullAspect& aspect, const TrackerOptions& o) {
  PairJudgement j;
  double first_s = time_s, along_sum = 0.0, along_sq = 0.0, across_sum = 0.0, gap_sum = 0.0,
         extent_sum = 0.0;
  for (const PairSample& s : history) {
    if (s.time_s < time_s - o.merge_window_s - 1e-9) continue;
    first_s = std::min(first_s, s.time_s);
    ++j.samples;
    along_sum += s.along_m;
    along_sq += s.along_m * s.along_m;
    across_sum += s.across_m;
    gap_sum += s.gap_m;
    extent_sum += s.extent_m;
  }
  if (j.samples < kMinSamples || time_s - first_s < kMinWindowShare * o.merge_window_s) return j;
  const double n = j.samples;
  // Extents: one hull, no longer than a ship, the gap one that a hull may show without edges.
  if (gap_sum / n > o.merge_gap_m || extent_sum / n > o.max_ship_length_m) return j;
  // Range difference: the mean over the window against its standard error, the model's
  // within-frame error unless the samples scatter more.
  j.along_mean_m = along_sum / n;
  const double scatter_sd =
      std::sqrt(std::max(0.0, along_sq / n - j.along_mean_m * j.along_mean_m));
  const double n_independent = std::max(1.0, n / kFramesPerIndependentSample);
  const double se = std::max(scatter_sd, pair_range_sd_m) / std::sqrt(n_independent);
  const double aspect_m =
      std::min(aspect.along_max_m, aspect.along_per_across * std::abs(across_sum / n));
  j.along_limit_m = o.group_range_sigmas * se + o.merge_along_m + aspect_m;
  if (std::abs(j.along_mean_m) > j.along_limit_m) return j;
  // Separation steady over the whole history: parts of one hull do not drift apart.
  const Line along = FitLine(history, [](const PairSample& s) { return s.along_m; });
  const Line across = FitLine(history, [](const PairSample& s) { return s.across_m; });
  j.along_rate_mps = along.rate;
  j.across_rate_mps = across.rate;
  if (std::abs(along.rate) > 2.0 * along.rate_se + o.merge_speed_mps) return j;
  if (std::abs(across.rate) > 2.0 * across.rate_se + o.merge_speed_mps) return j;
  j.one_ship = true;
  return j;
}

void TargetPairs::Add(int id_a, int id_b, PairSample sample) {
  if (id_a > id_b) {
    std::swap(id_a, id_b);
    sample.along_m = -sample.along_m;
    sample.across_m = -sample.across_m;
  }
  pairs_[{id_a, id_b}].push_back(sample);
}

const std::deque<PairSample>* TargetPairs::Find(int id_a, int id_b) const {
  const auto it = pairs_.find({id_a, id_b});
  return it == pairs_.end() ? nullptr : &it->second;
}

void TargetPairs::Forget(double time_s) {
  for (auto it = pairs_.begin(); it != pairs_.end();) {
    auto& h = it->second;
    while (!h.empty() && h.front().time_s < time_s - kPairMemoryS) h.pop_front();
    it = h.empty() ? pairs_.erase(it) : std::next(it);
  }
}

void TargetPairs::Remove(int id) {
  for (auto it = pairs_.begin(); it != pairs_.end();) {
    it = (it->first.first == id || it->first.second == id) ? pairs_.erase(it) : std::next(it);
  }
}

}  // namespace lookout
