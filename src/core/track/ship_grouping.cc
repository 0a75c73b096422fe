#include "core/track/ship_grouping.h"

#include "core/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lookout {
namespace {

int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

double StereoRangeSd(double range_m, double focal_px, double baseline_m, double disparity_sd_px) {
  return range_m * range_m / (focal_px * baseline_m) * disparity_sd_px;
}

std::vector<std::vector<int>> GroupIntoShips(const std::vector<ClusterTrack>& tracks,
                                             const std::vector<int>& candidates, double focal_px,
                                             double baseline_m, const TrackerOptions& options) {
  const int n = static_cast<int>(candidates.size());
  std::vector<double> range(n), sd(n);
  for (int i = 0; i < n; ++i) {
    range[i] = tracks[candidates[i]].xz_m.norm();
    sd[i] = StereoRangeSd(range[i], focal_px, baseline_m, options.group_disparity_sd_px);
  }
  // Sorted by levelled column, so only neighbours within reach need a look.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto u_of = [&](int i) { return tracks[candidates[i]].position.u; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return u_of(a) < u_of(b); });
  double nearest_m = 1e12, widest_px = 0.0;
  for (int i = 0; i < n; ++i) {
    nearest_m = std::min(nearest_m, range[i]);
    widest_px = std::max(widest_px, tracks[candidates[i]].half_width);
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int a = 0; a < n; ++a) {
    const int i = order[a];
    const ClusterTrack& ti = tracks[candidates[i]];
    for (int b = a + 1; b < n; ++b) {
      const int j = order[b];
      const ClusterTrack& tj = tracks[candidates[j]];
      const double mean_range = 0.5 * (range[i] + range[j]);
      const double gap_px = tj.position.u - ti.position.u - ti.half_width - tj.half_width;
      // Columns are sorted: once the gap is too wide even at the nearest range, stop.
      const double least_gap_px = tj.position.u - ti.position.u - ti.half_width - widest_px;
      if (least_gap_px / focal_px * nearest_m > options.group_gap_m) break;
      if (std::max(0.0, gap_px) / focal_px * mean_range > options.group_gap_m) continue;
      const double range_tolerance =
          options.group_range_sigmas * std::hypot(sd[i], sd[j]) + options.group_gap_m;
      if (std::abs(range[i] - range[j]) > range_tolerance) continue;
      parent[Root(parent, i)] = Root(parent, j);
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = Root(parent, i);
    if (group_of[r] < 0) {
      group_of[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[r]].push_back(candidates[i]);
  }
  for (auto& g : groups) std::sort(g.begin(), g.end());
  return groups;
}

}  // namespace lookout
