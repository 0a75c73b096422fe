#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Where a target is in its life (ARPA practice): acquiring until confirmed, tracking while
// measured, lost while coasting on its last estimate; then it is dropped and its number freed.
enum class TrackState { kAcquiring, kTracking, kLost };
const char* TrackStateName(TrackState state);  // "acquiring", "tracking", "lost"

// How a target was started: by the tracker, or picked by the officer (ch. 3.4).
enum class TargetOrigin { kAutomatic, kManual };

// A cluster of verified points in one frame (ch. 6.2, Fig. 6-2): the running mean of image
// position and disparity of points of one polarity, with its extent, for overlays.
struct Cluster {
  int track_id = -1;              // spatio-temporal cluster it joined (ch. 6.3); -1: none yet
  int polarity = 0;               // +1 / -1 (ch. 6.4)
  double u_px = 0.0, v_px = 0.0;  // mean, original left image
  double disparity_px = 0.0;      // mean of the frame's points
  double u_min_px = 0.0, u_max_px = 0.0, v_min_px = 0.0, v_max_px = 0.0;
  int points = 0;
  Eigen::Vector3d world_m = Eigen::Vector3d::Zero();  // mean of the points, world frame
};

// One past position of a target, for trails on the plan view.
struct TrailPoint {
  double time_s = 0.0;
  Eigen::Vector2d xz_m = Eigen::Vector2d::Zero();  // world X (starboard), Z (ahead)
};

// A tracked target as the officer sees it. World frame (ch. 7): level, heading-fixed, moving
// with own ship; X to starboard, Z ahead. Bearings and courses clockwise from own heading.
// Quantities not yet known (course while acquiring, CPA of a target moving with us) are NaN.
struct Target {
  int id = 0;  // 1..99, stable while the target lives (NMEA TTM)
  TrackState state = TrackState::kAcquiring;
  TargetOrigin origin = TargetOrigin::kAutomatic;
  double time_s = 0.0;  // of the estimate
  double first_seen_s = 0.0;
  Eigen::Vector2d xz_m = Eigen::Vector2d::Zero();              // filtered position
  Eigen::Vector2d velocity_rel_mps = Eigen::Vector2d::Zero();  // relative to own ship, world
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();        // of (x, z, vx, vz)
  double range_m = 0.0;
  double bearing_deg = 0.0;
  double range_sd_m = 0.0;
  // Over ground (ARPA's true vector) when true_motion_valid; without own ship's velocity over
  // ground they are the relative ones, as if own ship lay stopped, and displays must not call
  // them true.
  double course_deg = 0.0;  // relative to own heading, clockwise
  double speed_kn = 0.0;
  bool true_motion_valid = false;  // own ship's velocity over ground was known
  double course_sd_deg = 0.0;
  double speed_sd_kn = 0.0;
  // Course, speed, CPA and TCPA are known well enough to be shown, sent and alarmed on
  // (VectorValid, tracker.h); before, the target is acquiring its vector: none, or one marked
  // provisional.
  bool vector_valid = false;
  double rel_course_deg = 0.0;  // relative motion, as ARPA's relative vector
  double rel_speed_kn = 0.0;
  double cpa_m = 0.0;     // closest point of approach, from the relative motion
  double tcpa_s = 0.0;    // time to it; negative once passed
  double bcr_m = 0.0;     // bow crossing range: where it crosses our heading line ahead
  double bct_s = 0.0;     // time to that; NaN when it never crosses ahead
  double length_m = 0.0;  // estimated from the bow and stern edges (ch. 6.4)
  // Aspect: own ship's bearing seen from the target relative to its heading (taken as its
  // course over ground), -180..180: 0 bow on, +-90 broadside, 180 stern on; positive, we see
  // its starboard side. NaN while its vector is not valid.
  double aspect_deg = 0.0;
  double confidence = 0.0;  // 0..1
  // Box in the original left image (for overlays): columns and rows spanned by its clusters.
  double u_min_px = 0.0, u_max_px = 0.0, v_min_px = 0.0, v_max_px = 0.0;
  std::vector<TrailPoint> trail;  // past positions, oldest first
};

}  // namespace lookout
