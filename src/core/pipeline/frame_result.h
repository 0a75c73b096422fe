#pragma once

#include "core/alert/alert_manager.h"
#include "core/detect/salient_points.h"
#include "core/fusion/ais_contact.h"
#include "core/fusion/target_identity.h"
#include "core/geometry/rotation.h"
#include "core/horizon/ship_motion.h"
#include "core/pipeline/own_ship_input.h"
#include "core/stereo/measured_point.h"
#include "core/stereo/ssd_matcher.h"
#include "core/track/target.h"

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Wall-clock time of each stage of one frame, in milliseconds.
struct StageTimes {
  double motion_ms = 0.0;  // hull points, sea-sky lines, attitude (ch. 7)
  double rectify_ms = 0.0;
  double preprocess_ms = 0.0;  // channel, smoothing, colour adjustment
  double detect_ms = 0.0;
  double match_ms = 0.0;
  double triangulate_ms = 0.0;
  double track_ms = 0.0;
  double total_ms = 0.0;
};

// Everything one frame produced, so that displays draw and never recompute (GUIDE §2).
struct FrameResult {
  int64_t frame_index = -1;
  double time_s = 0.0;
  Attitude attitude;                        // own-ship attitude used for the world frame
  ShipMotion motion;                        // how it was found (set by Pipeline)
  int band_top_px = 0, band_bottom_px = 0;  // rectified rows searched
  std::vector<SalientPoint> salient;        // rectified left image coordinates
  MatchStats match_stats;
  int sea_surface_points = 0;  // verified, but lying on the sea: dropped
  std::vector<MeasuredPoint> points;
  std::vector<Cluster> clusters;           // this frame's clusters (ch. 6.2)
  std::vector<Target> targets;             // tracked targets after this frame, by id
  OwnShipInput own_ship;                   // own ship as the tracker had it (set by Pipeline)
  std::vector<Alert> alerts;               // not normal after this frame, alarms first
  std::vector<AlertChange> alert_changes;  // since the last frame: for the log and ALF
  std::optional<AlertPriority> sounding;   // what the display sounds now
  std::vector<int> alerts_suppressed;      // targets the officer silenced for good
  // AIS fusion (issue 18 item 8, fusion/): every AIS contact at this frame (fused_target the
  // camera target it is associated with, 0 for AIS only), who each camera target is (one per
  // target, in the targets' order: source camera or fused, MMSI, name), and the camera-minus-
  // AIS residuals of the fused targets since the start, the live calibration check.
  std::vector<AisContact> ais;
  std::vector<TargetIdentity> identities;
  AisResiduals ais_residuals;
  StageTimes times;
};

}  // namespace lookout
