#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/geometry/rotation.h"
#include "core/sim/scenario.h"
#include "core/sim/vessel_model.h"
#include "core/util/units.h"

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Where a vessel is at one instant, in the world frame (relative to own ship).
struct VesselPose {
  Eigen::Vector3d position_world;    // waterline amidships, on the sea sphere
  Eigen::Matrix3d world_from_local;  // columns: its starboard, up, bow directions
  double course_deg = 0.0;           // over ground, relative to own heading, clockwise
  double speed_kn = 0.0;             // over ground
};

// A vessel as seen from one eye: its frame relative to that eye, ready for casting rays.
struct PlacedVessel {
  size_t index = 0;  // into the scenario's targets
  Eigen::Matrix3d local_from_world;
  Eigen::Vector3d eye_local;  // the eye in the vessel's frame
};

struct VesselHit {
  size_t index = 0;
  RayHit hit;  // hit.t is the distance from the eye
};

PlacedVessel PlaceVessel(size_t index, const VesselPose& pose, const Eigen::Vector3d& eye_world);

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
  // Its true rotation to the ship in frame `frame`: the calibration's φ plus the vibration.
  Eigen::Vector3d PhiAt(Side side, int frame) const;
  // Every vessel at time_s, placed for rays from eye_world.
  std::vector<PlacedVessel> PlaceVessels(double time_s, const Eigen::Vector3d& eye_world) const;
  // The nearest of `candidates` that the ray eye + t dir (dir unit) meets before the sea:
  // what the images show and the ground truth says, in one rule.
  std::optional<VesselHit> NearestVesselHit(const std::vector<const PlacedVessel*>& candidates,
                                            const Eigen::Vector3d& eye_world,
                                            const Eigen::Vector3d& dir) const;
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
