// The tracker's options, declared once in parameter tables (GUIDE §2): keys, descriptions,
// units and ranges for Check(), options files and the options editor.
#include "core/track/tracker.h"

namespace lookout {

const ParameterTable<ClusterOptions>& ClusterParameters() {
  using O = ClusterOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Double("max_du_px", "Column distance of a point from a cluster's running mean", "px",
                  0.5, 500, [](O& o) -> double& { return o.max_du_px; })
          .Double("max_dv_px", "Row distance of a point from a cluster's running mean", "px", 0.5,
                  500, [](O& o) -> double& { return o.max_dv_px; })
          .Double("max_dd_px", "Disparity difference of a point from a cluster's mean", "px", 0.01,
                  50, [](O& o) -> double& { return o.max_dd_px; })
          .Double("max_dd_share", "Or this share of the disparity, whichever is larger", "", 0, 1,
                  [](O& o) -> double& { return o.max_dd_share; })
          .Bool("split_polarity", "Cluster (+) and (-) edges separately (ch. 6.4)",
                [](O& o) -> bool& { return o.split_polarity; })
          .Int("min_points", "Smaller clusters are dropped", "", 1, 1000,
               [](O& o) -> int& { return o.min_points; });
  return table;
}

void ClusterOptions::Check() const { CheckParameters(ClusterParameters(), *this, "cluster."); }

const ParameterTable<TrackerOptions>& TrackerParameters() {
  using O = TrackerOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Nest("cluster.", ClusterParameters(), [](O& o) -> ClusterOptions& { return o.cluster; })
          .Double("gate_du_px", "Column gate around a tracked cluster's predicted place", "px", 0.5,
                  500, [](O& o) -> double& { return o.gate_du_px; })
          .Double("gate_dv_px", "Row gate around a tracked cluster's predicted place", "px", 0.5,
                  500, [](O& o) -> double& { return o.gate_dv_px; })
          .Double("gate_dd_px", "Disparity gate around a tracked cluster's prediction", "px", 0.01,
                  50, [](O& o) -> double& { return o.gate_dd_px; })
          .Double("gate_dd_share", "Or this share of the disparity, whichever is larger", "", 0, 1,
                  [](O& o) -> double& { return o.gate_dd_share; })
          .Int("confirm_hits", "Hits before a cluster counts (feedback against glitter, ch. 6.3)",
               "", 1, 100, [](O& o) -> int& { return o.confirm_hits; })
          .Int("max_misses", "Frames without a hit before a cluster is removed", "", 1, 1000,
               [](O& o) -> int& { return o.max_misses; })
          .Int("candidate_max_misses",
               "Frames without a hit before an unconfirmed cluster is removed", "", 1, 1000,
               [](O& o) -> int& { return o.candidate_max_misses; })
          .Double("candidate_gate_share", "Gates of unconfirmed clusters, as a share of the gates",
                  "", 0.05, 1, [](O& o) -> double& { return o.candidate_gate_share; })
          .Double("disparity_cutoff_hz",
                  "Butterworth low-pass on cluster disparity, Eq. (4-11); 0: off", "Hz", 0, 100,
                  [](O& o) -> double& { return o.disparity_cutoff_hz; })
          .Double("group_gap_m", "Largest gap across the line of sight inside one ship", "m", 0,
                  1000, [](O& o) -> double& { return o.group_gap_m; })
          .Double("group_range_sigmas",
                  "Range agreement of one ship's clusters, in standard deviations", "", 0.1, 100,
                  [](O& o) -> double& { return o.group_range_sigmas; })
          .Double("group_disparity_sd_px",
                  "Disparity error between two clusters of one frame (matching only)", "px", 0.001,
                  10, [](O& o) -> double& { return o.group_disparity_sd_px; })
          .Double("disparity_sd_px",
                  "Expected disparity error of one frame (Kalman measurement noise)", "px", 0.001,
                  10, [](O& o) -> double& { return o.disparity_sd_px; })
          .Double("bearing_sd_deg", "Expected bearing error of one frame", "deg", 0.0001, 10,
                  [](O& o) -> double& { return o.bearing_sd_deg; })
          .Double("centre_sd_m",
                  "How much a ship's measured middle moves about on it between frames", "m", 0,
                  1000, [](O& o) -> double& { return o.centre_sd_m; })
          .Double("centre_sd_share", "... at most this share of the target's apparent width", "",
                  0.01, 10, [](O& o) -> double& { return o.centre_sd_share; })
          .Double("acceleration_sd_mps2", "Targets' manoeuvring (Kalman process noise)", "m/s2",
                  0.0001, 10, [](O& o) -> double& { return o.acceleration_sd_mps2; })
          .Double("merge_after_s",
                  "A target that is part of an older one merges into it once this old", "s", 0, 600,
                  [](O& o) -> double& { return o.merge_after_s; })
          .Double("merge_window_s", "Two targets are judged one ship on separations this long", "s",
                  0.1, 60, [](O& o) -> double& { return o.merge_window_s; })
          .Double("merge_gap_m", "Largest gap between the ends of two targets that may be one ship",
                  "m", 0, 1000, [](O& o) -> double& { return o.merge_gap_m; })
          .Double("max_ship_length_m", "Largest extent of one ship across the line of sight", "m",
                  10, 1000, [](O& o) -> double& { return o.max_ship_length_m; })
          .Double("merge_along_m",
                  "Range difference of two parts of one hull broadside, beyond the stereo error",
                  "m", 0, 1000, [](O& o) -> double& { return o.merge_along_m; })
          .Double("merge_aspect_course_sd_deg",
                  "Course s.d. from which the aspect widens one hull's range difference; 0: never",
                  "deg", 0, 90, [](O& o) -> double& { return o.merge_aspect_course_sd_deg; })
          .Double("merge_speed_mps",
                  "Largest drift of the separation, or velocity difference, of one ship's parts",
                  "m/s", 0, 20, [](O& o) -> double& { return o.merge_speed_mps; })
          .Double("vector_max_velocity_sd_kn", "A vector is valid once its velocity s.d. is this",
                  "kn", 0.01, 100, [](O& o) -> double& { return o.vector_max_velocity_sd_kn; })
          .Double("vector_max_course_sd_deg",
                  "And, for a target making way, once its course s.d. is this", "deg", 0.01, 180,
                  [](O& o) -> double& { return o.vector_max_course_sd_deg; })
          .Double("vector_course_speed_kn", "Targets this fast or faster need a known course", "kn",
                  0, 100, [](O& o) -> double& { return o.vector_course_speed_kn; })
          .Double("confirm_s", "Acquiring until seen this long", "s", 0, 600,
                  [](O& o) -> double& { return o.confirm_s; })
          .Double("lost_after_s", "Lost after this long without measurements", "s", 0.1, 600,
                  [](O& o) -> double& { return o.lost_after_s; })
          .Double("drop_after_s", "Dropped, number freed, after this long lost", "s", 0.1, 3600,
                  [](O& o) -> double& { return o.drop_after_s; })
          .Double("trail_interval_s", "One past position every", "s", 0.1, 600,
                  [](O& o) -> double& { return o.trail_interval_s; })
          .Int("trail_points", "Past positions kept per target", "", 0, 10000,
               [](O& o) -> int& { return o.trail_points; });
  return table;
}

void TrackerOptions::Check() const { CheckParameters(TrackerParameters(), *this); }

}  // namespace lookout
