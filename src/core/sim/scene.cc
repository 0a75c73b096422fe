#include "core/sim/scene.h"

#include "core/geometry/earth.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace lookout {

namespace {
uint32_t Mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}
}  // namespace

double HashUniform(unsigned a, unsigned b, unsigned c, unsigned d) {
  uint32_t h = Mix(a + 0x9e3779b9U);
  h = Mix(h ^ (b + 0x85ebca6bU));
  h = Mix(h ^ (c + 0xc2b2ae35U));
  h = Mix(h ^ (d + 0x27d4eb2fU));
  return (h >> 8) * (1.0 / 16777216.0);
}

double HashNormal(unsigned a, unsigned b, unsigned c, unsigned d) {
  const double u1 = std::max(1e-12, HashUniform(a, b, c, d));
  const double u2 = HashUniform(a ^ 0x5bd1e995U, b, c, d);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

SceneModel::SceneModel(const Scenario& scenario)
    : scenario_(scenario), rig_(ScenarioRig(scenario)) {
  for (const TargetSpec& t : scenario_.targets) vessels_.push_back(BuildVesselModel(t));
}

Attitude SceneModel::AttitudeAt(double t) const {
  const auto wave = [t](const SinusoidSpec& s) {
    return s.amplitude_deg * std::sin(2.0 * M_PI * t / s.period_s + DegToRad(s.phase_deg));
  };
  return Attitude{wave(scenario_.own_ship.roll), wave(scenario_.own_ship.pitch)};
}

VesselPose SceneModel::VesselAt(size_t index, double t) const {
  const TargetSpec& spec = scenario_.targets.at(index);
  const double speed = spec.speed_kn * kKnotMps;
  const double c0 = DegToRad(spec.course_deg);
  const double rate = DegToRad(spec.turn_rate_deg_s);
  double x = spec.start_x_m, z = spec.start_z_m, course = c0;
  if (std::abs(rate) < 1e-9) {
    x += speed * t * std::sin(c0);
    z += speed * t * std::cos(c0);
  } else {
    // Constant turn: the course grows linearly, the track is a circle of radius v / rate.
    course = c0 + rate * t;
    x += speed / rate * (std::cos(c0) - std::cos(course));
    z += speed / rate * (std::sin(course) - std::sin(c0));
  }
  // The world frame moves with own ship: fixed things slide astern at own speed.
  z -= scenario_.own_ship.speed_kn * kKnotMps * t;
  VesselPose pose;
  pose.position_world = SeaSurfacePoint(x, z);
  const Eigen::Vector3d up = LocalUp(pose.position_world);
  Eigen::Vector3d bow(std::sin(course), 0.0, std::cos(course));
  bow = (bow - bow.dot(up) * up).normalized();
  pose.world_from_local.col(0) = up.cross(bow);  // starboard (world axes are X right, Y up)
  pose.world_from_local.col(1) = up;
  pose.world_from_local.col(2) = bow;
  pose.course_deg = std::fmod(RadToDeg(course) + 720.0, 360.0);
  pose.speed_kn = spec.speed_kn;
  return pose;
}

Eigen::Vector3d SceneModel::VibrationDeg(Side side, int frame) const {
  const double sd = scenario_.rig.vibration_deg;
  if (sd <= 0.0) return Eigen::Vector3d::Zero();
  const unsigned s = scenario_.seed, c = static_cast<unsigned>(side) + 11u;
  const unsigned f = static_cast<unsigned>(frame);
  return sd *
         Eigen::Vector3d(HashNormal(s, c, f, 1), HashNormal(s, c, f, 2), HashNormal(s, c, f, 3));
}

double SceneModel::CaptureTime(Side side, int frame) const {
  const double nominal = frame / scenario_.fps;
  const double sd = scenario_.rig.timestamp_jitter_ms * 1e-3;
  if (sd <= 0.0) return nominal;
  const unsigned c = static_cast<unsigned>(side) + 21u;
  // Never before the recording starts.
  return std::max(0.0,
                  nominal + sd * HashNormal(scenario_.seed, c, static_cast<unsigned>(frame), 4));
}

PlacedVessel PlaceVessel(size_t index, const VesselPose& pose, const Eigen::Vector3d& eye_world) {
  const Eigen::Matrix3d local_from_world = pose.world_from_local.transpose();
  return {index, local_from_world, local_from_world * (eye_world - pose.position_world)};
}

std::vector<PlacedVessel> SceneModel::PlaceVessels(double time_s,
                                                   const Eigen::Vector3d& eye_world) const {
  std::vector<PlacedVessel> placed;
  for (size_t i = 0; i < vessels_.size(); ++i)
    placed.push_back(PlaceVessel(i, VesselAt(i, time_s), eye_world));
  return placed;
}

std::optional<VesselHit> SceneModel::NearestVesselHit(
    const std::vector<const PlacedVessel*>& candidates, const Eigen::Vector3d& eye_world,
    const Eigen::Vector3d& dir) const {
  double nearest = IntersectSea(eye_world, dir).value_or(1e12);
  std::optional<VesselHit> best;
  for (const PlacedVessel* p : candidates) {
    const std::optional<RayHit> hit =
        IntersectVessel(vessels_[p->index], p->eye_local, p->local_from_world * dir);
    if (hit && hit->t < nearest) {
      nearest = hit->t;
      best = VesselHit{p->index, *hit};
    }
  }
  return best;
}

Eigen::Vector3d SceneModel::PhiAt(Side side, int frame) const {
  return rig_.camera(side).phi_deg + VibrationDeg(side, frame);
}

Camera SceneModel::CameraAt(Side side, int frame, double time_s) const {
  RigCamera cam = rig_.camera(side);
  cam.phi_deg = PhiAt(side, frame);
  return cam.InWorld(AttitudeAt(time_s));
}

}  // namespace lookout
