#pragma once

#include "core/geometry/rig.h"
#include "core/horizon/hull_points.h"
#include "core/horizon/sea_sky_line.h"
#include "core/horizon/ship_attitude.h"
#include "core/io/stereo_frame.h"
#include "core/util/parameters.h"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace lookout {

// The moving-ship stage of Fig. 7-3: hull points give each camera's rotation to the ship
// (ch. 7.2.2), then the sea-sky line in both images gives the ship's roll and pitch
// (ch. 7.2.3, 7.3). Runs before the measurement, which then works in the level world frame.
struct MotionOptions {
  bool horizon = true;      // roll and pitch from the sea-sky line when no attitude is given
  bool hull_points = true;  // camera rotations from the hull points when the rig has them
  // A fit whose lines disagree with the model by more than this is not used (one camera saw
  // a deck edge or a coastline rather than the horizon).
  double max_residual_px = 3.0;
  // Without a usable line the last attitude is kept for this long, then the ship is assumed
  // level (and the result says so).
  double hold_s = 2.0;
  SeaSkyLineOptions sea_sky_line;
  HullPointOptions hull;
  void Check() const;
};

// Keys, descriptions and ranges of MotionOptions (options files' `motion:` section).
const ParameterTable<MotionOptions>& MotionParameters();

// Where this frame's attitude came from.
enum class AttitudeSource { kGiven, kHorizon, kHeld, kLevel };
const char* AttitudeSourceName(AttitudeSource source);

struct ShipMotion {
  Attitude attitude;  // used for this frame
  AttitudeSource source = AttitudeSource::kLevel;
  SeaSkyLine lines[2];                    // per Side, in the original images
  AttitudeEstimate estimate;              // from the lines (invalid when they were not used)
  std::array<CameraRotation, 2> cameras;  // per Side; measured=false: as calibrated
  double time_ms = 0.0;
};

class ShipMotionEstimator {
 public:
  // `hull` tracks the rig's hull points; null when the rig has none or they are not used.
  ShipMotionEstimator(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull);
  ~ShipMotionEstimator();

  // `given`: an attitude from an IMU or the simulator's truth, used as is when present.
  ShipMotion Estimate(const StereoFrame& frame, const std::optional<Attitude>& given,
                      const MotionOptions& options);
  void Reset();

 private:
  StereoRig rig_;
  std::unique_ptr<HullPointTracker> hull_;
  SeaSkyLineDetector detectors_[2];
  std::optional<Attitude> last_good_;
  double last_good_time_s_ = 0.0;
};

}  // namespace lookout
