#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// One frame as the multi-object tracking benchmarks see it: the truth objects to be tracked
// in it, the tracker's hypotheses, and their distances. Identities are any integers, stable
// across frames.
struct MotFrame {
  std::vector<int> truth_ids;
  std::vector<int> hypothesis_ids;
  // truth x hypothesis distance (m); not finite (infinity or NaN) where a pair is farther
  // apart than the threshold T, so can never correspond.
  Eigen::MatrixXd distance_m;
};

// A mismatch: in frame `frame` (index into the frames) truth `truth_id` was paired anew with
// `to_hypothesis`, having last been paired with `from_hypothesis`.
struct MotSwitch {
  size_t frame = 0;
  int truth_id = 0;
  int from_hypothesis = 0;
  int to_hypothesis = 0;
};

// CLEAR-MOT (K. Bernardin, R. Stiefelhagen, "Evaluating Multiple Object Tracking
// Performance: The CLEAR MOT Metrics", EURASIP J. Image and Video Processing 2008:246309).
struct ClearMot {
  int truth = 0;                         // Σ g_t: truth objects over all frames
  int matches = 0;                       // Σ c_t: correspondences made
  int misses = 0;                        // Σ m_t: truth objects without one (false negatives)
  int false_positives = 0;               // Σ fp_t: hypotheses without one
  int switches = 0;                      // Σ mme_t: mismatches (identity switches)
  std::vector<MotSwitch> switch_events;  // every mismatch, in frame order
  double distance_sum_m = 0.0;           // Σ d_t over the correspondences
  double mota = 0.0;                     // 1 - (Σ m_t + fp_t + mme_t) / Σ g_t; NaN without truth
  double motp_m = 0.0;  // Σ d_t / Σ c_t, metres (lower is better); NaN without matches
};

// Per frame: (1) a correspondence of the previous frame is kept while both are present and
// within the threshold; (2) the truths and hypotheses left are paired by the Hungarian method,
// as many pairs as the threshold allows, of least total distance; (3) a new correspondence
// whose truth last corresponded to another hypothesis (in the last frame it had one, however
// long ago) is a mismatch; (4) unpaired truths are misses, unpaired hypotheses false positives.
ClearMot ComputeClearMot(const std::vector<MotFrame>& frames);

// Identity scores (E. Ristani, F. Solera, R. Zou, R. Cucchiara, C. Tomasi, "Performance
// Measures and a Data Set for Multi-Target, Multi-Camera Tracking", ECCV 2016 workshops): one
// global one-to-one assignment of hypothesis identities to truth identities that maximises the
// ID true positives, the frames in which an assigned pair is within the threshold.
struct IdentityScores {
  int truth = 0;       // truth detections (identity-frames)
  int hypotheses = 0;  // hypothesis detections
  int idtp = 0;        // frames of an assigned pair within the threshold
  int idfn = 0;        // truth - idtp
  int idfp = 0;        // hypotheses - idtp
  double idp = 0.0;    // idtp / (idtp + idfp); NaN without hypotheses
  double idr = 0.0;    // idtp / (idtp + idfn); NaN without truth
  double idf1 = 0.0;   // 2 idtp / (2 idtp + idfp + idfn); NaN without either
  std::vector<std::pair<int, int>> assignment;  // (truth id, hypothesis id) with idtp > 0
};

// The assignment by the Hungarian method over the per-pair counts of frames within the
// threshold (every pair in a frame counts, not only the frame's own correspondences).
IdentityScores ComputeIdentityScores(const std::vector<MotFrame>& frames);

}  // namespace lookout
