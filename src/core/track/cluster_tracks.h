#pragma once

#include "core/track/butterworth.h"
#include "core/track/clustering.h"

#include <vector>

namespace lookout {

struct TrackerOptions;

// A cluster followed through the sequence (ch. 6.3).
struct ClusterTrack {
  int id = 0;
  int polarity = 0;
  LevelledPoint position;  // last measured (levelled pixels, raw disparity)
  double u_rate = 0.0, v_rate = 0.0, d_rate = 0.0;  // per second, for the prediction
  double half_width = 0.0;                          // levelled px
  Butterworth2 disparity_filter{0.0};               // Eq. (4-11)
  double disparity_filtered = 0.0;
  Eigen::Vector2d xz_m = Eigen::Vector2d::Zero();  // world, at the filtered disparity
  Cluster last;                                    // last frame cluster, for overlays
  int hits = 0;
  int misses = 0;  // frames in a row without a hit
  double last_hit_s = 0.0;
  bool hit = false;             // in the current frame
  bool confirmed = false;       // hit at least confirm_hits times (feedback, ch. 6.3)
  double candidate_cost = 0.0;  // sum of squared normalised residuals while a candidate
  int target_id = 0;            // target it belongs to (0: none yet)
};

// Spatio-temporal clustering (ch. 6.3): the clusters of time t are kept; the clusters of t+1
// join the nearest compatible one on its predicted place; unassigned ones start candidates;
// a track not hit for max_misses frames is removed; a candidate counts only once it has been
// hit confirm_hits times, which removes glitter that never repeats. Until then it has tighter
// gates and fewer misses allowed, and its hits must fall near its predictions on average:
// chance alignments of glitter spread evenly over the gate, a real target's stay near centre.
class ClusterTracks {
 public:
  // Associates the frame's clusters, sets each one's cluster.track_id.
  void Update(std::vector<FrameCluster>* clusters, double time_s, const TrackerOptions& options);
  // The world frame turned (own ship turned): every bearing grows by `bearing_change_deg`, each
  // track's levelled column by as much times the focal length.
  void Turn(double bearing_change_deg, double focal_px);
  std::vector<ClusterTrack>& tracks() { return tracks_; }
  const std::vector<ClusterTrack>& tracks() const { return tracks_; }
  void Reset();

 private:
  std::vector<ClusterTrack> tracks_;
  int next_id_ = 1;
};

}  // namespace lookout
