#pragma once

#include "core/track/cluster_tracks.h"

#include <vector>

namespace lookout {

struct TrackerOptions;

// Range standard deviation of a stereo point at range_m (Eq. 4-8 in its ΔZ = Z² δ / (f L_B)
// form, 4-12): what the grouping and the Kalman filter expect from one frame.
double StereoRangeSd(double range_m, double focal_px, double baseline_m, double disparity_sd_px);

// Groups the given cluster tracks into ships (ch. 6.4 and the dissertation's future work on 3D
// proximity): two clusters are one ship when their ranges agree within group_range_sigmas of
// the stereo range error between two points of one frame (group_disparity_sd_px; plus
// group_gap_m, for ships seen at an angle) and the gap between
// them across the line of sight is at most group_gap_m. Chains join: bow (+) and stern (-)
// edges of a long hull are linked through the superstructure between them. Returns groups of
// indices into `tracks`, each sorted.
std::vector<std::vector<int>> GroupIntoShips(const std::vector<ClusterTrack>& tracks,
                                             const std::vector<int>& candidates, double focal_px,
                                             double baseline_m, const TrackerOptions& options);

}  // namespace lookout
