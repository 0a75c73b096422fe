#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/geometry/rotation.h"
#include "core/sim/scenario.h"
#include "core/sim/vessel_model.h"

namespace lookout {

inline constexpr double kKnotMps = 1852.0 / 3600.0;

// Where a vessel is at one instant, in the world frame (relative to own ship).
struct VesselPose {
  Eigen::Vector3d position_world;     // waterline amidships, on the sea sphere
  Eigen::Matrix3d world_from_local;   // columns: its starboard, up, bow directions
  double course_deg = 0.0;            // over ground, relative to own heading, clockwise
  double speed_kn = 0.0;              // over ground
};

// The scenario's kinematics: own-ship attitude, vessel motion, camera poses at any time.
class SceneModel {
 public:
  explicit SceneModel(const Scenario& scenario);

  const Scenario& scenario() const { return scenario_; }
  const StereoRig& rig() const { return rig_; }  // the calibration (no vibration)
  const std::vector<VesselModel>& vessels() const { return vessels_; }

  Attitude AttitudeAt(double time_s) const;
  VesselPose VesselAt(size_t index, double time_s) const;
  // The camera as it really was at capture time of frame `frame`, vibration included.
  Camera CameraAt(Side side, int frame, double time_s) const;
  // Capture time of a camera's frame: frame / fps plus its timestamp jitter.
  double CaptureTime(Side side, int frame) const;

 private:
  Eigen::Vector3d VibrationDeg(Side side, int frame) const;

  Scenario scenario_;
  StereoRig rig_;
  std::vector<VesselModel> vessels_;
};

// A repeatable pseudo-random value in [0, 1) from integer keys (no shared state: thread-safe).
double HashUniform(unsigned a, unsigned b, unsigned c, unsigned d);
// A repeatable standard normal value from integer keys.
double HashNormal(unsigned a, unsigned b, unsigned c, unsigned d);

}  // namespace lookout
