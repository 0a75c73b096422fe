#pragma once

#include "core/util/parameters.h"

namespace lookout {

// The AIS association's error model, gate and hysteresis (issue 18 item 8). The gate is the
// camera target's own uncertainty (its track covariance, Target::covariance) plus what AIS
// and own ship add, so it widens with range as the stereo range error does (Eq. 4-12).
struct FusionOptions {
  bool enabled = true;
  // AIS position error, s.d. per axis: the station's GNSS (IMO: better than 10 m with DGNSS,
  // tens of metres without) and our own GNSS together.
  double ais_position_sd_m = 10.0;  // 0..200
  // Reports arrive up to this long after their fix (the slot, the receiver; 0.2-1 s in the
  // simulator): latency x speed along the target's course.
  double ais_latency_s = 1.0;  // 0..10
  // Gyro error (IMO A.424: 0.75 deg settle point): turns every AIS position about own ship.
  double heading_sd_deg = 1.0;  // 0..5
  // Range bias the track's covariance does not hold: the rig's calibration (a relative yaw
  // error gives a range error growing with range, Eq. 4-7), as a share of the range.
  double range_bias_share = 0.03;  // 0..0.3
  // Ships without AIS dimensions: the camera sees their near side, up to half a length off.
  double assumed_length_m = 50.0;  // 0..500
  // AIS SOG and COG noise and own velocity's error, for the vector check.
  double sog_sd_kn = 0.5;   // 0..5
  double cog_sd_deg = 3.0;  // 0..30
  // A pair is in the gate while the squared Mahalanobis distance of the position (2 d.o.f.),
  // and of the velocity once the camera's vector is settled, stays below this: 13.8 is the
  // 99.9 % point of chi-square with 2 degrees of freedom.
  double gate_chi2 = 13.8;  // 1..100
  // The camera's vector counts once its s.d. are below these (as the bridge report's).
  double settled_course_sd_deg = 10.0;  // 1..90
  double settled_speed_sd_kn = 1.0;     // 0.1..10
  // Hysteresis: associated after this long as the frames' best pair within the gate;
  // dissociated after this long out of it (or paired elsewhere).
  double associate_after_s = 3.0;    // 0..60
  double dissociate_after_s = 10.0;  // 0..120
  // The cost of an associated pair is multiplied by this in the frame's assignment, so a
  // rival has to be clearly better, for associate_after_s, to take its AIS contact.
  double keep_factor = 0.5;  // 0.01..1
  // A target whose gate holds a second free contact nearly as well as its pair is ambiguous
  // (two ships moving as one, which the tracker may merge into one target spanning both): it
  // is not associated while the rival's cost is within this of its pair's, and an association
  // is let go at once when the rival becomes the better one. Squared Mahalanobis units: 4 is a
  // likelihood ratio of e^2, 7.4 to 1.
  double ambiguity_margin = 4.0;  // 0..50
  void Check() const;
};

// Keys, descriptions, units and ranges of FusionOptions (GUIDE §2); options files "fusion:".
const ParameterTable<FusionOptions>& FusionParameters();

}  // namespace lookout
