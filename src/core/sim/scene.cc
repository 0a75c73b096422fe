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

namespace {

// Own ship's track is integrated at this step (Simpson's rule) and interpolated between.
constexpr double kTrackStepS = 0.05;
// ... for the scenario's duration and this much beyond (navigation sentences after the last
// frame); later times extrapolate along the last course.
constexpr double kTrackMarginS = 120.0;

double Wave(const SinusoidSpec& s, double t) {
  return s.amplitude_deg * std::sin(2.0 * M_PI * t / s.period_s + DegToRad(s.phase_deg));
}
double WaveRateDegS(const SinusoidSpec& s, double t) {
  const double omega = 2.0 * M_PI / s.period_s;
  return s.amplitude_deg * omega * std::cos(omega * t + DegToRad(s.phase_deg));
}

double Wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

// A vector of the ground plane (east, north) as seen from a heading: world (x starboard, z
// ahead). A bearing b becomes b - heading.
Eigen::Vector2d WorldFromGround(const Eigen::Vector2d& east_north, double heading_deg) {
  const double h = DegToRad(heading_deg);
  return {std::cos(h) * east_north.x() - std::sin(h) * east_north.y(),
          std::sin(h) * east_north.x() + std::cos(h) * east_north.y()};
}
Eigen::Vector2d GroundFromWorld(const Eigen::Vector2d& xz, double heading_deg) {
  return WorldFromGround(xz, -heading_deg);
}

}  // namespace

SceneModel::SceneModel(const Scenario& scenario)
    : scenario_(scenario),
      rig_(ScenarioRig(scenario)),
      ground_(LatLon{scenario.own_ship.lat_deg, scenario.own_ship.lon_deg}) {
  for (const TargetSpec& t : scenario_.targets) vessels_.push_back(BuildVesselModel(t));
  heading0_deg_ = Wrap360(scenario_.own_ship.heading_deg + YawDeg(0.0));
  const auto velocity = [this](double t) -> Eigen::Vector2d { return VelocityMps(t); };
  const int steps =
      static_cast<int>(std::ceil((scenario_.duration_s + kTrackMarginS) / kTrackStepS));
  track_m_.reserve(static_cast<size_t>(steps) + 1);
  track_m_.push_back(Eigen::Vector2d::Zero());
  for (int i = 0; i < steps; ++i) {
    const double t0 = i * kTrackStepS;
    track_m_.push_back(
        track_m_.back() +
        kTrackStepS / 6.0 *
            (velocity(t0) + 4.0 * velocity(t0 + 0.5 * kTrackStepS) + velocity(t0 + kTrackStepS)));
  }
}

Attitude SceneModel::AttitudeAt(double t) const {
  return Attitude{Wave(scenario_.own_ship.roll, t), Wave(scenario_.own_ship.pitch, t)};
}

double SceneModel::YawDeg(double t) const { return Wave(scenario_.own_ship.yaw, t); }

Eigen::Vector2d SceneModel::VelocityMps(double t) const {
  const double c = DegToRad(CourseDeg(t));
  return SpeedKn(t) * kKnotMps * Eigen::Vector2d(std::sin(c), std::cos(c));
}

double SceneModel::CourseDeg(double t) const {
  double course = scenario_.own_ship.heading_deg;
  for (const ManoeuvreSpec& m : scenario_.own_ship.manoeuvres) {
    if (m.turn_rate_deg_s) {
      course += *m.turn_rate_deg_s * std::clamp(t - m.start_s, 0.0, m.end_s - m.start_s);
    }
  }
  return course;
}

double SceneModel::SpeedKn(double t) const {
  // Speed changes in time order; each starts from the speed the ship has then.
  std::vector<const ManoeuvreSpec*> changes;
  for (const ManoeuvreSpec& m : scenario_.own_ship.manoeuvres) {
    if (m.speed_kn) changes.push_back(&m);
  }
  std::sort(changes.begin(), changes.end(),
            [](const ManoeuvreSpec* a, const ManoeuvreSpec* b) { return a->start_s < b->start_s; });
  double speed = scenario_.own_ship.speed_kn;
  for (const ManoeuvreSpec* m : changes) {
    if (t <= m->start_s) break;
    const double share = std::min(1.0, (t - m->start_s) / (m->end_s - m->start_s));
    speed += (*m->speed_kn - speed) * share;
  }
  return speed;
}

OwnShipPose SceneModel::OwnShipAt(double t) const {
  OwnShipPose pose;
  const double last_s = (static_cast<double>(track_m_.size()) - 1.0) * kTrackStepS;
  const Eigen::Vector2d velocity = VelocityMps(t);
  if (t <= 0.0) {
    pose.east_north_m = velocity * t;
  } else if (t >= last_s) {
    pose.east_north_m = track_m_.back() + velocity * (t - last_s);
  } else {
    // Cubic Hermite between the integrated samples, with the velocity at both ends.
    const size_t i = static_cast<size_t>(t / kTrackStepS);
    const double t0 = static_cast<double>(i) * kTrackStepS;
    const double u = (t - t0) / kTrackStepS;
    const auto v = [this](double time) -> Eigen::Vector2d { return VelocityMps(time); };
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    pose.east_north_m = h00 * track_m_[i] + h10 * kTrackStepS * v(t0) + h01 * track_m_[i + 1] +
                        h11 * kTrackStepS * v(t0 + kTrackStepS);
  }
  pose.heading_deg = Wrap360(CourseDeg(t) + YawDeg(t));
  pose.cog_deg = Wrap360(CourseDeg(t));
  pose.speed_kn = SpeedKn(t);
  double rate_deg_s = WaveRateDegS(scenario_.own_ship.yaw, t);
  for (const ManoeuvreSpec& m : scenario_.own_ship.manoeuvres) {
    if (m.turn_rate_deg_s && t >= m.start_s && t < m.end_s) rate_deg_s += *m.turn_rate_deg_s;
  }
  pose.rot_deg_per_min = rate_deg_s * 60.0;
  return pose;
}

LatLon SceneModel::OwnPositionAt(double t) const {
  return ground_.ToLatLon(OwnShipAt(t).east_north_m);
}

double SceneModel::TurnedDeg(double t) const {
  const double turned = std::fmod(OwnShipAt(t).heading_deg - heading0_deg_ + 540.0, 360.0);
  return turned - 180.0;
}

VesselTrack SceneModel::VesselTrackAt(size_t index, double t) const {
  const TargetSpec& spec = scenario_.targets.at(index);
  const double speed = spec.speed_kn * kKnotMps;
  // The start and course are given relative to own heading at t = 0.
  const double c0 = DegToRad(spec.course_deg + heading0_deg_);
  const double rate = DegToRad(spec.turn_rate_deg_s);
  Eigen::Vector2d p = GroundFromWorld({spec.start_x_m, spec.start_z_m}, heading0_deg_);
  double course = c0;
  if (std::abs(rate) < 1e-9) {
    p += speed * t * Eigen::Vector2d(std::sin(c0), std::cos(c0));
  } else {
    // Constant turn: the course grows linearly, the track is a circle of radius v / rate.
    course = c0 + rate * t;
    p += speed / rate *
         Eigen::Vector2d(std::cos(c0) - std::cos(course), std::sin(course) - std::sin(c0));
  }
  VesselTrack track;
  track.east_north_m = p;
  track.course_deg = Wrap360(RadToDeg(course));
  track.speed_kn = spec.speed_kn;
  track.turn_rate_deg_s = spec.turn_rate_deg_s;
  return track;
}

LatLon SceneModel::VesselPositionAt(size_t index, double t) const {
  return ground_.ToLatLon(VesselTrackAt(index, t).east_north_m);
}

VesselPose SceneModel::VesselAt(size_t index, double t) const {
  const VesselTrack track = VesselTrackAt(index, t);
  const OwnShipPose own = OwnShipAt(t);
  // The world frame moves and turns with own ship: relative to it, fixed things slide astern at
  // own speed and turn the other way when it turns.
  const Eigen::Vector2d xz =
      WorldFromGround(track.east_north_m - own.east_north_m, own.heading_deg);
  const double course = DegToRad(track.course_deg - own.heading_deg);
  VesselPose pose;
  pose.position_world = SeaSurfacePoint(xz.x(), xz.y());
  const Eigen::Vector3d up = LocalUp(pose.position_world);
  Eigen::Vector3d bow(std::sin(course), 0.0, std::cos(course));
  bow = (bow - bow.dot(up) * up).normalized();
  pose.world_from_local.col(0) = up.cross(bow);  // starboard (world axes are X right, Y up)
  pose.world_from_local.col(1) = up;
  pose.world_from_local.col(2) = bow;
  pose.course_deg = Wrap360(RadToDeg(course));
  pose.speed_kn = track.speed_kn;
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
