#include "core/horizon/ship_motion.h"

#include <chrono>
#include <cmath>

namespace lookout {

const ParameterTable<MotionOptions>& MotionParameters() {
  using O = MotionOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Bool("horizon",
                "Roll and pitch from the sea-sky line when no IMU attitude is given (ch. 7.3)",
                [](O& o) -> bool& { return o.horizon; })
          .Bool("hull_points",
                "Each camera's rotation from the hull points, when the rig has them (ch. 7.2.2)",
                [](O& o) -> bool& { return o.hull_points; })
          .Double("max_residual_px",
                  "Lines farther than this from the fitted attitude are not used", "px", 0.01, 50,
                  [](O& o) -> double& { return o.max_residual_px; })
          .Double("hold_s",
                  "Without a usable line, keep the last attitude this long, then assume level", "s",
                  0, 60, [](O& o) -> double& { return o.hold_s; })
          .Nest("hull.", HullPointParameters(), [](O& o) -> HullPointOptions& { return o.hull; });
  return table;
}

void MotionOptions::Check() const {
  CheckParameters(MotionParameters(), *this, "motion.");  // hull options too (nested)
  sea_sky_line.Check();
}

const char* AttitudeSourceName(AttitudeSource source) {
  switch (source) {
    case AttitudeSource::kGiven:
      return "given";
    case AttitudeSource::kHorizon:
      return "horizon";
    case AttitudeSource::kHeld:
      return "held";
    case AttitudeSource::kLevel:
      return "level";
  }
  return "?";
}

ShipMotionEstimator::ShipMotionEstimator(const StereoRig& rig,
                                         std::unique_ptr<HullPointTracker> hull)
    : rig_(rig),
      hull_(std::move(hull)),
      detectors_{SeaSkyLineDetector(rig.left.intrinsics.u0),
                 SeaSkyLineDetector(rig.right.intrinsics.u0)} {}

ShipMotionEstimator::~ShipMotionEstimator() = default;

void ShipMotionEstimator::Reset() {
  for (SeaSkyLineDetector& d : detectors_) d.Reset();
  if (hull_) hull_->Reset();
  last_good_.reset();
}

ShipMotion ShipMotionEstimator::Estimate(const StereoFrame& frame,
                                         const std::optional<Attitude>& given,
                                         const MotionOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  ShipMotion motion;
  // Fig. 7-3: first each camera's rotation to the ship, then the ship's posture with it.
  StereoRig rig = rig_;
  if (options.hull_points && hull_ && hull_->enabled()) {
    motion.cameras = hull_->Update(frame, options.hull);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const CameraRotation& c = motion.cameras[static_cast<int>(side)];
      if (c.has_phi()) rig.camera(side).phi_deg = c.phi_deg;
    }
  }
  const double time_s = frame.left_time_s;
  if (given) {
    motion.attitude = *given;
    motion.source = AttitudeSource::kGiven;
  } else if (options.horizon) {
    motion.lines[0] = detectors_[0].Detect(frame.left, options.sea_sky_line);
    motion.lines[1] = detectors_[1].Detect(frame.right, options.sea_sky_line);
    const AttitudeEstimate e = EstimateAttitude(rig, motion.lines[0], motion.lines[1]);
    if (e.valid && e.residual_px <= options.max_residual_px) {
      motion.estimate = e;
      motion.attitude = e.attitude;
      motion.source = AttitudeSource::kHorizon;
      last_good_ = e.attitude;
      last_good_time_s_ = time_s;
    } else if (last_good_ && time_s - last_good_time_s_ <= options.hold_s) {
      motion.attitude = *last_good_;
      motion.source = AttitudeSource::kHeld;
    }
  }
  motion.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return motion;
}

}  // namespace lookout
