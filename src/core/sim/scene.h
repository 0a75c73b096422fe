#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/geometry/rotation.h"
#include "core/nav/geodesy.h"
#include "core/sim/scenario.h"
#include "core/sim/vessel_model.h"
#include "core/util/units.h"

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// Own ship at one instant on the ground plane (x east, y north, metres from its start).
struct OwnShipPose {
  Eigen::Vector2d east_north_m = Eigen::Vector2d::Zero();
  double heading_deg = 0.0;      // true, 0..360, yaw included: the world frame's Z
  double cog_deg = 0.0;          // true course over ground, 0..360 (the manoeuvres' course)
  double speed_kn = 0.0;         // over ground
  double rot_deg_per_min = 0.0;  // rate of turn of the heading, positive to starboard
};

// A vessel on the ground plane: what its AIS station reports.
struct VesselTrack {
  Eigen::Vector2d east_north_m = Eigen::Vector2d::Zero();
  double course_deg = 0.0;  // true, 0..360
  double speed_kn = 0.0;
  double turn_rate_deg_s = 0.0;
};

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
  // Own ship's track, heading and speed; its position as latitude and longitude.
  OwnShipPose OwnShipAt(double time_s) const;
  LatLon OwnPositionAt(double time_s) const;
  // How far own heading has turned since t = 0 (wrapped to [-180, 180)): the scene turns the
  // other way about own ship (the sun's azimuth relative to the heading too).
  double TurnedDeg(double time_s) const;
  VesselPose VesselAt(size_t index, double time_s) const;
  VesselTrack VesselTrackAt(size_t index, double time_s) const;
  LatLon VesselPositionAt(size_t index, double time_s) const;
  const LocalTangentPlane& ground() const { return ground_; }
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
  double CourseDeg(double time_s) const;  // own course over ground, manoeuvres only
  double SpeedKn(double time_s) const;
  Eigen::Vector2d VelocityMps(double time_s) const;  // over ground, east and north
  double YawDeg(double time_s) const;

  Scenario scenario_;
  StereoRig rig_;
  std::vector<VesselModel> vessels_;
  LocalTangentPlane ground_;
  // Own ship's track integrated at kTrackStepS from t = 0 (ground plane, metres).
  std::vector<Eigen::Vector2d> track_m_;
  double heading0_deg_ = 0.0;  // own heading at t = 0, yaw included
};

// A repeatable pseudo-random value in [0, 1) from integer keys (no shared state: thread-safe).
double HashUniform(unsigned a, unsigned b, unsigned c, unsigned d);
// A repeatable standard normal value from integer keys.
double HashNormal(unsigned a, unsigned b, unsigned c, unsigned d);

}  // namespace lookout
