#pragma once

#include "core/nav/ais_targets.h"
#include "core/nav/nmea_data.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// What the placement of AIS contacts needs of own ship (pipeline's OwnShipInput has it).
struct AisOwnShip {
  std::optional<LatLon> position;               // valid (not stale)
  std::optional<double> heading_deg;            // true, valid
  std::optional<Eigen::Vector2d> velocity_mps;  // over ground, world frame
};

// One AIS station as the displays and the fusion see it at a frame. World frame as Target's
// (X starboard, Z ahead, heading-relative); angles relative to own heading unless named true.
// Unknown values are NaN.
struct AisContact {
  uint32_t mmsi = 0;
  std::string name;  // empty until static data arrives
  std::string callsign;
  bool class_b = false;
  std::optional<int> ship_type;
  double length_m = 0.0;  // from the dimensions; NaN without
  double beam_m = 0.0;
  LatLon position;               // the station's reference point, dead-reckoned to the frame
  double age_s = 0.0;            // since its last position report
  bool lost = false;             // silent for longer than its class allows (AisLostAfterS)
  double course_true_deg = 0.0;  // COG
  double speed_kn = 0.0;         // SOG
  double heading_true_deg = 0.0;
  // Own position and heading were valid: the figures below are set, else NaN.
  bool placed = false;
  // Hull centre (the reference point moved by the dimensions along the AIS heading, or COG):
  // what the cameras see the middle of.
  Eigen::Vector2d xz_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();      // over ground, world frame
  Eigen::Vector2d velocity_rel_mps = Eigen::Vector2d::Zero();  // less own velocity
  double range_m = 0.0;
  double bearing_deg = 0.0;  // relative to own heading, clockwise
  double course_deg = 0.0;   // over ground, relative to own heading
  // From the relative motion, with track's ComputeEncounter (as the tracker's targets); NaN
  // without own velocity or without SOG/COG.
  double cpa_m = 0.0;
  double tcpa_s = 0.0;
  double bcr_m = 0.0;
  double bct_s = 0.0;
  int fused_target = 0;  // the camera target it is associated with; 0: AIS only
};

// The table's stations at a frame placed into own ship's world frame from own position and
// true heading (nav's WorldFromLatLon); velocity from SOG along COG; CPA/TCPA from the
// relative motion. Without own position or heading only the geographic fields are set.
std::vector<AisContact> PlaceAisContacts(const std::vector<AisTarget>& targets,
                                         const AisOwnShip& own);

}  // namespace lookout
