#include "core/pipeline/pipeline.h"

#include "core/fusion/ais_association.h"
#include "core/pipeline/frozen_image_watch.h"
#include "core/track/template_follower.h"

#include <chrono>
#include <cmath>
#include <map>

namespace lookout {

void PipelineOptions::Check() const {
  motion.Check();
  measurement.Check();
  tracking.Check();
  alerts.Check();
  fusion.Check();
}

struct Pipeline::State {
  State(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull)
      : motion(rig, std::move(hull)),
        measurement(rig),
        tracker(measurement.rectification().focal_px(), measurement.rectification().baseline_m()),
        right_phi_deg(rig.right.phi_deg) {}

  ShipMotionEstimator motion;
  StereoMeasurement measurement;
  Tracker tracker;
  BridgeAlerts alerts;
  FrozenImageWatch frozen[2];  // left, right
  AisAssociator fusion;
  std::map<int, TemplateFollower> manual;  // by target number
  Eigen::Vector3d right_phi_deg;           // the calibration's
  MeasurementOptions last_options;
  double last_time_s = 0.0;
  bool has_frame = false;

  // Follows each manual target's template into this frame and measures it.
  std::vector<ManualMeasurement> FollowManual(const MeasurementOptions& options) {
    std::vector<ManualMeasurement> out;
    const StereoRectification& rect = measurement.rectification();
    for (auto& [id, follower] : manual) {
      ManualMeasurement m;
      m.id = id;
      const auto at = follower.Follow(measurement.left_rectified(), measurement.rectified_rows());
      if (at) {
        m.left_px = rect.ToOriginal(Side::kLeft, *at);
        if (const auto p = measurement.MeasurePoint(*at, options)) {
          m.found = true;
          m.xz_m = Eigen::Vector2d(p->world_m.x(), p->world_m.z());
        }
      }
      out.push_back(m);
    }
    return out;
  }
};

Pipeline::Pipeline(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull)
    : state_(std::make_unique<State>(rig, std::move(hull))) {}
Pipeline::~Pipeline() = default;

const StereoRectification& Pipeline::rectification() const {
  return state_->measurement.rectification();
}

FrameResult Pipeline::ProcessFrame(const StereoFrame& frame, const OwnShipInput& own_ship,
                                   const PipelineOptions& options) {
  options.Check();
  State& s = *state_;
  if (frame.left.empty() || frame.right.empty()) return CoastFrame(frame, own_ship, options);
  ShipMotion motion = s.motion.Estimate(frame, own_ship.attitude, options.motion);
  RigPose pose{motion.attitude, {}};
  for (int c = 0; c < 2; ++c) {
    if (motion.cameras[c].has_phi()) pose.phi_deg[c] = motion.cameras[c].phi_deg;
  }
  // Cameras that are not synchronised: on a turn the right one took its image that much later,
  // turned by the rate of turn times the delay (at 3 deg/s, 2 ms are 0.1 px of disparity on the
  // dissertation's rig, 30 m of range at 1.5 km). The measurement, in the world frame of the
  // left capture, takes that turn as part of the right camera's rotation to the ship: a yaw of
  // the ship to starboard by e is phi_y - e (camera_from_ship = Rx Ry Rz, Eq. 7-2).
  if (own_ship.rot_deg_per_min && !frame.right.empty() && !frame.left.empty()) {
    const double turn_deg =
        *own_ship.rot_deg_per_min / 60.0 * (frame.right_time_s - frame.left_time_s);
    if (std::abs(turn_deg) > 1e-7) {
      Eigen::Vector3d phi = pose.phi_deg[1].value_or(s.right_phi_deg);
      phi.y() -= turn_deg;
      pose.phi_deg[1] = phi;
    }
  }
  FrameResult result = s.measurement.Measure(frame, pose, options.measurement);
  result.times.motion_ms = motion.time_ms;
  result.times.total_ms += motion.time_ms;
  result.motion = std::move(motion);
  const auto start = std::chrono::steady_clock::now();
  Track(s.FollowManual(options.measurement), own_ship, options, &result);
  Fuse(own_ship, options, &result);
  RaiseAlerts(frame, options, &result);
  result.times.track_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.times.total_ms += result.times.track_ms;
  s.last_options = options.measurement;
  s.last_time_s = result.time_s;
  s.has_frame = true;
  return result;
}

// One camera lost (live input): nothing can be measured, the targets coast on their tracks.
FrameResult Pipeline::CoastFrame(const StereoFrame& frame, const OwnShipInput& own_ship,
                                 const PipelineOptions& options) {
  State& s = *state_;
  FrameResult result;
  result.frame_index = frame.index;
  result.time_s = frame.left.empty() ? frame.right_time_s : frame.left_time_s;
  std::vector<ManualMeasurement> manual_unseen;
  for (const auto& followed : s.manual) {
    ManualMeasurement m;
    m.id = followed.first;
    manual_unseen.push_back(m);
  }
  Track(manual_unseen, own_ship, options, &result);
  Fuse(own_ship, options, &result);
  RaiseAlerts(frame, options, &result);
  s.last_time_s = result.time_s;
  return result;
}

// The fusion stage (issue 18 item 8): the AIS stations placed around own ship and paired with
// the camera targets.
void Pipeline::Fuse(const OwnShipInput& own_ship, const PipelineOptions& options,
                    FrameResult* result) {
  AisOwnShip own{own_ship.position, own_ship.heading_deg, own_ship.velocity_mps};
  FusionResult fused = state_->fusion.Update(
      result->time_s, result->targets, PlaceAisContacts(own_ship.ais_targets, own), options.fusion);
  result->ais = std::move(fused.contacts);
  result->identities = std::move(fused.identities);
  result->ais_residuals = state_->fusion.residuals();
  // The stations went into `ais`; the copy in own_ship would only double every frame's size.
  result->own_ship.ais_targets.clear();
}

// The alert stage: conditions of the targets and sensors through the MSC.302(87) states.
void Pipeline::RaiseAlerts(const StereoFrame& frame, const PipelineOptions& options,
                           FrameResult* result) {
  State& s = *state_;
  SensorStatus sensors;
  sensors.left_camera = !frame.left.empty();
  sensors.right_camera = !frame.right.empty();
  sensors.left_frozen = s.frozen[0].Repeated(frame.left, frame.left_time_s);
  sensors.right_frozen = s.frozen[1].Repeated(frame.right, frame.right_time_s);
  sensors.attitude_measured = result->motion.source == AttitudeSource::kGiven ||
                              result->motion.source == AttitudeSource::kHorizon;
  result->alerts =
      s.alerts.Update(result->time_s, result->targets, sensors, options.alerts, result->ais);
  result->alert_changes = s.alerts.TakeChanges();
  result->sounding = s.alerts.Sounding();
  for (const Target& t : result->targets) {
    if (s.alerts.suppressed(t.id)) result->alerts_suppressed.push_back(t.id);
  }
}

// The tracker's step on this frame's points and manual measurements (ch. 6.3).
void Pipeline::Track(const std::vector<ManualMeasurement>& manual, const OwnShipInput& own_ship,
                     const PipelineOptions& options, FrameResult* result) {
  State& s = *state_;
  TrackerInput input;
  input.time_s = result->time_s;
  input.own_velocity_mps = own_ship.velocity_mps;
  input.own_heading_deg = own_ship.heading_deg;
  result->own_ship = own_ship;
  input.points = &result->points;
  input.manual = &manual;
  TrackerOutput tracked = s.tracker.Update(input, options.tracking);
  // Manual targets the tracker dropped (lost too long) stop being followed.
  for (auto it = s.manual.begin(); it != s.manual.end();) {
    const bool alive = std::any_of(tracked.targets.begin(), tracked.targets.end(),
                                   [&](const Target& t) { return t.id == it->first; });
    it = alive ? std::next(it) : s.manual.erase(it);
  }
  result->clusters = std::move(tracked.clusters);
  result->targets = std::move(tracked.targets);
}

int Pipeline::AcquireManualTarget(const Eigen::Vector2d& left_px) {
  State& s = *state_;
  if (!s.has_frame) return 0;
  // A pick on a target already tracked makes that target manual: no duplicate.
  constexpr double kPickMarginPx = 6.0;
  const Eigen::Vector2d rect = s.measurement.rectification().ToRectified(Side::kLeft, left_px);
  for (const Target& t : s.tracker.targets()) {
    if (left_px.x() >= t.u_min_px - kPickMarginPx && left_px.x() <= t.u_max_px + kPickMarginPx &&
        left_px.y() >= t.v_min_px - kPickMarginPx && left_px.y() <= t.v_max_px + kPickMarginPx) {
      s.tracker.MakeManual(t.id);
      TemplateFollower follower;
      if (follower.Start(s.measurement.left_rectified(), s.measurement.rectified_rows(), rect)) {
        s.manual.insert_or_assign(t.id, follower);
      }
      return t.id;
    }
  }
  // A click seldom lands exactly on an edge (a hull is flat inside): take the nearest point
  // of the row, then of the rows next to it, that can be followed and ranged.
  constexpr int kSnapPx = 8;
  for (int distance = 0; distance <= kSnapPx; ++distance) {
    for (int dv = -distance / 2; dv <= distance / 2; ++dv) {
      for (int sign : {-1, 1}) {
        const Eigen::Vector2d at = rect + Eigen::Vector2d(sign * (distance - std::abs(dv)), dv);
        TemplateFollower follower;
        if (!follower.Start(s.measurement.left_rectified(), s.measurement.rectified_rows(), at))
          continue;
        const auto point = s.measurement.MeasurePoint(at, s.last_options);
        if (!point) continue;
        const int id = s.tracker.StartManualTarget(
            s.last_time_s, Eigen::Vector2d(point->world_m.x(), point->world_m.z()));
        if (id != 0) s.manual.insert_or_assign(id, follower);
        return id;
      }
    }
  }
  return 0;
}

void Pipeline::CancelTarget(int id) {
  state_->tracker.Cancel(id);
  state_->manual.erase(id);
}

void Pipeline::CancelAllTargets() {
  state_->tracker.CancelAll();
  state_->manual.clear();
}

bool Pipeline::ApplyAlertCommand(const AlertCommand& command) {
  return state_->alerts.Apply(command);
}

AlertSnapshot Pipeline::CurrentAlerts() const { return state_->alerts.Snapshot(); }

void Pipeline::Reset() {
  state_->alerts.Reset();
  for (FrozenImageWatch& watch : state_->frozen) watch.Reset();
  state_->fusion.Reset();
  state_->motion.Reset();
  state_->tracker.Reset();
  state_->manual.clear();
  state_->has_frame = false;
}

}  // namespace lookout
