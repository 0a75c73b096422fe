#pragma once

#include "core/stereo/measured_point.h"
#include "core/track/target.h"
#include "core/util/parameters.h"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace lookout {

// Clustering of one frame's verified points (ch. 6.2, Fig. 6-2). Distances are in "levelled"
// pixels: azimuth and elevation angles times the focal length, so a cluster does not smear
// while the ship rolls; on a level ship they are the image's own pixels.
struct ClusterOptions {
  double max_du_px = 12.0;     // column distance from the running mean, 0.5..500
  double max_dv_px = 10.0;     // row distance, 0.5..500
  double max_dd_px = 0.6;      // disparity difference, 0.01..50
  double max_dd_share = 0.08;  // or this share of the disparity, whichever is larger, 0..1
  bool split_polarity = true;  // (+) and (-) edges cluster separately (ch. 6.4)
  int min_points = 2;          // smaller clusters are dropped, 1..1000
  void Check() const;
};

// Keys, descriptions, units and ranges of ClusterOptions (GUIDE §2).
const ParameterTable<ClusterOptions>& ClusterParameters();

// Spatio-temporal tracking (ch. 6.3), grouping into ships (ch. 6.4) and the filters.
struct TrackerOptions {
  ClusterOptions cluster;
  // Association of a frame's clusters to the tracked clusters, on their predicted place.
  double gate_du_px = 16.0;  // 0.5..500
  double gate_dv_px = 12.0;  // 0.5..500
  // A few times the frame-to-frame disparity noise of a cluster mean, which the cameras'
  // vibration makes common to the whole frame (~0.15 px on the demo rig until hull points
  // correct it, ch. 7.2.2).
  double gate_dd_px = 0.6;      // 0.01..50
  double gate_dd_share = 0.05;  // 0..1: ships closing fast at short range
  int confirm_hits = 5;  // M: hits before a cluster counts (feedback against glitter), 1..100
  int max_misses = 5;    // K: frames without a hit before a cluster is removed, 1..1000
  // Candidates (not yet confirmed) go sooner and must hit closer to their prediction: chance
  // alignments of glitter rarely repeat M times in a row in a small window.
  int candidate_max_misses = 2;       // 1..1000
  double candidate_gate_share = 0.5;  // of the gates, 0.05..1
  // Eq. (4-11): 2nd-order Butterworth low-pass on each cluster's disparity; 0 switches it off.
  double disparity_cutoff_hz = 0.0;  // 0..100
  // Clusters whose ranges agree and whose gap across the line of sight is below this are one
  // ship (bow and stern edges, superstructure between).
  double group_gap_m = 50.0;        // 0..1000
  double group_range_sigmas = 3.0;  // range agreement in standard deviations, 0.1..100
  // Disparity error between two clusters of one frame: matching alone, as the cameras'
  // vibration shifts both alike (so it is well below disparity_sd_px).
  double group_disparity_sd_px = 0.05;  // 0.001..10
  // Kalman filter on position (constant velocity): measurement and process noise.
  double disparity_sd_px = 0.15;  // 0.001..10
  double bearing_sd_deg = 0.03;   // 0.0001..10
  // How much a ship's measured middle moves about on it from frame to frame, as edges come
  // and go: it dominates across the line of sight, where the bearing itself is precise.
  double centre_sd_m = 20.0;  // 0..1000
  // ... at most this share of the target's apparent width (a small boat's middle cannot move
  // 20 m on it; a long ship's can), once its width is known. 0.01..10
  double centre_sd_share = 0.4;
  double acceleration_sd_mps2 = 0.05;  // 0.0001..10
  // Two targets whose measured separation stays that of one hull are one ship whose middle
  // showed no edges (bow and stern): the younger merges into the older once it is this old
  // and the pair has been measured together over merge_window_s (target_pairs.h, JudgePair).
  double merge_after_s = 1.0;        // 0..600
  double merge_window_s = 1.5;       // 0.1..60: judged on the separations of this long
  double merge_gap_m = 350.0;        // 0..1000: a VLCC's flat deck between bow and bridge
  double max_ship_length_m = 400.0;  // 10..1000: the extent both together may span across
  // Range difference two parts of one hull broadside may show beyond the stereo error (beam,
  // superstructure set back), 0..1000.
  double merge_along_m = 60.0;
  // Once the older's course s.d. is this or less, its aspect lets the two differ in range by
  // what an end-on hull would (0: never, taken as broadside), 0..90.
  double merge_aspect_course_sd_deg = 0.0;
  double merge_speed_mps = 1.0;  // largest drift of their separation, or difference of
                                 // their filters' velocities once both are known, 0..20
  // A target's vector (course, speed, CPA, TCPA) is valid, and shown, once the filter knows
  // its velocity to this s.d. and, for one making way (vector_course_speed_kn or more), its
  // course; before, the target is "acquiring" its vector (Target::vector_valid).
  double vector_max_velocity_sd_kn = 1.0;  // 0.01..100
  double vector_max_course_sd_deg = 10.0;  // 0.01..180
  double vector_course_speed_kn = 3.0;     // 0..100
  double confirm_s = 2.0;          // acquiring -> tracking after this long with hits, 0..600
  double lost_after_s = 3.0;       // tracking -> lost without measurements, 0.1..600
  double drop_after_s = 30.0;      // lost -> dropped, number freed, 0.1..3600
  double trail_interval_s = 10.0;  // one trail point every, 0.1..600
  int trail_points = 36;           // kept, 0..10000
  void Check() const;
};

// Keys, descriptions, units and ranges of TrackerOptions, "cluster." ones included.
const ParameterTable<TrackerOptions>& TrackerParameters();

// Whether a target's vector is known well enough to be shown, sent or alarmed on (see
// TrackerOptions::vector_max_velocity_sd_kn): the one definition of Target::vector_valid.
bool VectorValid(const Target& target, const TrackerOptions& options);

// A manual target's measurement in one frame (ch. 3.4): its template found and triangulated.
struct ManualMeasurement {
  int id = 0;
  bool found = false;  // false: the template was lost or the point did not match
  Eigen::Vector2d xz_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();  // original left image
};

// One frame's input to the tracker.
struct TrackerInput {
  double time_s = 0.0;
  // Own ship's velocity over ground in the world frame (X starboard, Z ahead): its SOG along
  // its COG relative to the heading. Targets' true course and speed come from it (ARPA's true
  // vectors); empty: unknown, and targets' motion is relative only (true_motion_valid false).
  std::optional<Eigen::Vector2d> own_velocity_mps;
  // Own true heading. When it changes between frames own ship turned, and with it the world
  // frame: the tracker turns its state by as much the other way. Empty: taken as unchanged.
  std::optional<double> own_heading_deg;
  const std::vector<MeasuredPoint>* points = nullptr;
  const std::vector<ManualMeasurement>* manual = nullptr;
};

struct TrackerOutput {
  std::vector<Cluster> clusters;
  std::vector<Target> targets;  // by id
};

// The tracker of ch. 6 with a Kalman filter per target. State across frames; one per pipeline.
// `focal_px` and `baseline_m` are the rectified rig's, for disparity-based range errors.
class Tracker {
 public:
  Tracker(double focal_px, double baseline_m);
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  TrackerOutput Update(const TrackerInput& input, const TrackerOptions& options);
  void Reset();

  // Manual acquisition: a new target at a measured position; its number, or 0 when all 99
  // are in use. It is then fed by ManualMeasurements with that number (and by clusters that
  // fall on it).
  int StartManualTarget(double time_s, const Eigen::Vector2d& xz_m);
  // An automatic target the officer picked becomes manual: it is kept while its template is
  // followed even if its clusters fade. False when there is no such target.
  bool MakeManual(int id);
  // The target (or every target) is dropped and its number freed.
  void Cancel(int id);
  void CancelAll();
  // Targets as after the last update (for picking in the display's thread of the pipeline).
  const std::vector<Target>& targets() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace lookout
