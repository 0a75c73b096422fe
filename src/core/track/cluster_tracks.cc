#include "core/track/cluster_tracks.h"

#include "core/track/kalman.h"
#include "core/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace lookout {
namespace {

// Rates are smoothed, as one frame's mean moves with the points that happen to be found.
constexpr double kRateGain = 0.3;
// Largest mean squared normalised residual of a candidate's hits: points spread evenly over
// the gate give 1 (1/3 per axis); a target's cluster means stay well inside.
constexpr double kMaxCandidateCost = 0.5;

}  // namespace

void ClusterTracks::Reset() {
  tracks_.clear();
  next_id_ = 1;
}

void ClusterTracks::Turn(double bearing_change_deg, double focal_px) {
  if (bearing_change_deg == 0.0) return;
  const double du_px = focal_px * bearing_change_deg * 3.14159265358979323846 / 180.0;
  for (ClusterTrack& track : tracks_) {
    track.position.u += du_px;
    track.xz_m = TurnBearing(track.xz_m, bearing_change_deg);
  }
}

void ClusterTracks::Update(std::vector<FrameCluster>* clusters, double time_s,
                           const TrackerOptions& options) {
  // Candidate pairs within the gates around each track's predicted place, best first.
  std::vector<std::tuple<double, int, int>> pairs;
  for (int t = 0; t < static_cast<int>(tracks_.size()); ++t) {
    ClusterTrack& track = tracks_[t];
    track.hit = false;
    const double since = time_s - track.last_hit_s;
    const double pu = track.position.u + track.u_rate * since;
    const double pv = track.position.v + track.v_rate * since;
    const double pd = track.position.disparity_px + track.d_rate * since;
    const double share = track.confirmed ? 1.0 : options.candidate_gate_share;
    for (int c = 0; c < static_cast<int>(clusters->size()); ++c) {
      const FrameCluster& fc = (*clusters)[c];
      if (options.cluster.split_polarity && fc.cluster.polarity != track.polarity) continue;
      const double du = std::abs(fc.levelled.u - pu) / (share * options.gate_du_px);
      const double dv = std::abs(fc.levelled.v - pv) / (share * options.gate_dv_px);
      const double dd = std::abs(fc.levelled.disparity_px - pd) /
                        (share * DisparityTolerance(pd, options.gate_dd_px, options.gate_dd_share));
      if (du <= 1.0 && dv <= 1.0 && dd <= 1.0)
        pairs.emplace_back(du * du + dv * dv + dd * dd, t, c);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> cluster_taken(clusters->size(), 0);
  for (const auto& [cost, t, c] : pairs) {
    ClusterTrack& track = tracks_[t];
    if (track.hit || cluster_taken[c]) continue;
    cluster_taken[c] = 1;
    FrameCluster& fc = (*clusters)[c];
    const double since = time_s - track.last_hit_s;
    if (since > 0.0) {
      track.u_rate += kRateGain * ((fc.levelled.u - track.position.u) / since - track.u_rate);
      track.v_rate += kRateGain * ((fc.levelled.v - track.position.v) / since - track.v_rate);
      track.d_rate +=
          kRateGain *
          ((fc.levelled.disparity_px - track.position.disparity_px) / since - track.d_rate);
    }
    track.position = fc.levelled;
    track.disparity_filtered = track.disparity_filter.Filter(fc.levelled.disparity_px, since);
    track.hit = true;
    track.misses = 0;
    ++track.hits;
    track.last_hit_s = time_s;
    if (!track.confirmed) {
      track.candidate_cost += cost;
      track.confirmed = track.hits >= options.confirm_hits &&
                        track.candidate_cost <= kMaxCandidateCost * (track.hits - 1);
    }
    fc.cluster.track_id = track.id;
    track.last = fc.cluster;
    track.half_width = 0.5 * (fc.u_max - fc.u_min);
  }

  // Misses, removal after max_misses frames.
  for (ClusterTrack& track : tracks_) {
    if (!track.hit) ++track.misses;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const ClusterTrack& t) {
                                 return t.misses >= (t.confirmed ? options.max_misses
                                                                 : options.candidate_max_misses);
                               }),
                tracks_.end());

  // Unassigned clusters start candidate tracks.
  for (size_t c = 0; c < clusters->size(); ++c) {
    if (cluster_taken[c]) continue;
    FrameCluster& fc = (*clusters)[c];
    ClusterTrack track;
    track.id = next_id_++;
    track.polarity = fc.cluster.polarity;
    track.position = fc.levelled;
    track.disparity_filter = Butterworth2(options.disparity_cutoff_hz);
    track.disparity_filtered = track.disparity_filter.Filter(fc.levelled.disparity_px, 0.0);
    track.half_width = 0.5 * (fc.u_max - fc.u_min);
    track.hits = 1;
    track.hit = true;
    track.last_hit_s = time_s;
    track.confirmed = options.confirm_hits <= 1;
    fc.cluster.track_id = track.id;
    track.last = fc.cluster;
    tracks_.push_back(track);
  }

  // World position at the filtered disparity: range scales inversely with disparity.
  for (ClusterTrack& track : tracks_) {
    if (!track.hit) continue;
    const Eigen::Vector2d raw(track.last.world_m.x(), track.last.world_m.z());
    const double scale = track.disparity_filtered > 0.0
                             ? track.position.disparity_px / track.disparity_filtered
                             : 1.0;
    track.xz_m = raw * scale;
  }
}

}  // namespace lookout
