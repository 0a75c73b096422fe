#include "core/sim/frame_renderer.h"

#include "core/geometry/earth.h"
#include "core/geometry/horizon_geometry.h"

#include <cmath>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace lookout {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json PoseJson(const Camera& camera) {
  const Eigen::Matrix3d r = camera.camera_from_world().transpose();
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(json::array({r(i, 0), r(i, 1), r(i, 2)}));
  return {{"rotation", rows}, {"translation_m", Vec(camera.center_world())}};
}

json HorizonJson(const Camera& camera) {
  const HorizonLine line = ExpectedHorizon(camera);
  json points = json::array();
  const int w = camera.intrinsics().width_px;
  for (int k = 0; k <= 8; ++k) {
    const double u = (w - 1) * k / 8.0;
    if (const std::optional<double> v = HorizonRowAt(camera, u)) points.push_back({u, *v});
  }
  return {{"in_view", line.in_view},
          {"theta_deg", line.theta_deg},
          {"v_px", line.v_px},
          {"slope", line.slope},
          {"points_px", points}};
}

json PixelJson(const Camera& camera, const Eigen::Vector3d& world) {
  const std::optional<Eigen::Vector2d> px = camera.Project(world);
  if (!px) return nullptr;
  return json::array({px->x(), px->y()});
}

const char* ViewState(const VesselView& v, double hidden_m, double height_m) {
  if (!v.in_front) return "out_of_view";
  if (v.covered_pixels > 0) return hidden_m > 0.0 ? "partly_hull_down" : "visible";
  return hidden_m >= height_m ? "hull_down" : "hidden";
}

}  // namespace

Eigen::Vector3f SensorGain(const Scenario& scenario, Side side) {
  const unsigned c = static_cast<unsigned>(side);
  Eigen::Vector3f gain;
  for (int k = 0; k < 3; ++k) {
    gain[k] = static_cast<float>(1.0 + scenario.rig.gain_spread *
                                           HashNormal(scenario.seed, 31u + c, k, 9u));
  }
  return gain;
}

StereoSimulator::StereoSimulator(const Scenario& scenario)
    : scene_(scenario),
      left_(scene_.rig().left, scenario.supersampling),
      right_(scene_.rig().right, scenario.supersampling) {
  gain_[0] = SensorGain(scenario, Side::kLeft);
  gain_[1] = SensorGain(scenario, Side::kRight);
}

SimulatedFrame StereoSimulator::Render(int frame) const {
  const Scenario& sc = scene_.scenario();
  const double time_s = frame / sc.fps;
  SimulatedFrame out;
  out.frame.index = frame;
  json cameras = json::object();
  std::vector<VesselPose> poses_at[2];
  std::vector<VesselView> views[2];
  Camera cams[2];
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int c = static_cast<int>(side);
    const double t = scene_.CaptureTime(side, frame);
    for (size_t i = 0; i < scene_.vessels().size(); ++i)
      poses_at[c].push_back(scene_.VesselAt(i, t));
    cams[c] = scene_.CameraAt(side, frame, t);
    // The sun stays where it is on the sky while own ship turns under it.
    EnvironmentSpec environment = sc.environment;
    environment.sun_azimuth_deg -= scene_.TurnedDeg(t);
    const SeaSkyShader shader(environment, sc.seed, frame, c, t);
    const ViewRenderer& renderer = side == Side::kLeft ? left_ : right_;
    const Attitude att = scene_.AttitudeAt(t);
    const std::vector<PlacedBoard> boards = PlaceHullMarkers(sc.rig.hull_markers, att);
    RenderedView view = renderer.Render(scene_, poses_at[c], cams[c], shader, gain_[c],
                                        sc.rig.camera.blur_px, sc.environment.noise_sigma,
                                        (uint64_t(sc.seed) << 32) ^ (uint64_t(frame) << 1) ^ c,
                                        boards, &scratch_[c]);
    (side == Side::kLeft ? out.frame.left : out.frame.right) = view.image;
    (side == Side::kLeft ? out.frame.left_time_s : out.frame.right_time_s) = t;
    views[c] = std::move(view.vessels);
    json& cam_json = cameras[SideName(side)];
    cam_json = {{"time_s", t},
                {"roll_deg", att.roll_deg},
                {"pitch_deg", att.pitch_deg},
                {"world_from_camera", PoseJson(cams[c])},
                {"horizon", HorizonJson(cams[c])}};
    if (!sc.rig.hull_markers.empty()) {
      // Only with markers, so that recordings without them stay as they were.
      cam_json["phi_deg"] = Vec(scene_.PhiAt(side, frame));
      json markers = json::object();
      for (size_t k = 0; k < boards.size(); ++k) {
        markers[sc.rig.hull_markers[k].name] = PixelJson(cams[c], boards[k].center_world);
      }
      cam_json["hull_markers"] = markers;
    }
  }

  const Attitude att = scene_.AttitudeAt(time_s);
  json targets = json::array();
  const double cam_height = scene_.rig().HeightM();
  for (size_t i = 0; i < scene_.vessels().size(); ++i) {
    const TargetSpec& spec = sc.targets[i];
    const VesselModel& model = scene_.vessels()[i];
    const VesselPose pose = scene_.VesselAt(i, time_s);
    const double range = std::hypot(pose.position_world.x(), pose.position_world.z());
    const double hidden = HiddenHeightM(cam_height, range);
    json points = json::object();
    for (const NamedPoint& p : model.reference_points) {
      json entry = {{"world_m", Vec(pose.position_world + pose.world_from_local * p.local_m)}};
      for (int c = 0; c < 2; ++c) {
        // Each camera saw the vessel at its own capture time.
        const Eigen::Vector3d world =
            poses_at[c][i].position_world + poses_at[c][i].world_from_local * p.local_m;
        entry[std::string(SideName(static_cast<Side>(c))) + "_px"] = PixelJson(cams[c], world);
      }
      points[p.name] = entry;
    }
    json boxes = json::object();
    for (int c = 0; c < 2; ++c) {
      const VesselView& v = views[c][i];
      json box = {{"state", ViewState(v, hidden, model.box_max.y())}};
      if (v.covered_pixels > 0) {
        box["box_px"] = {v.u_min, v.v_min, v.u_max, v.v_max};
        box["pixels"] = v.covered_pixels;
      }
      boxes[SideName(static_cast<Side>(c))] = box;
    }
    targets.push_back(
        {{"name", spec.name},
         {"type", VesselTypeName(spec.type)},
         {"length_m", spec.length_m},
         {"position_m", Vec(pose.position_world)},
         {"range_m", range},
         {"bearing_deg",
          std::fmod(RadToDeg(std::atan2(pose.position_world.x(), pose.position_world.z())) + 360.0,
                    360.0)},
         {"course_deg", pose.course_deg},
         {"speed_kn", pose.speed_kn},
         {"hidden_height_m", hidden},
         {"points", points},
         {"views", boxes}});
    const LatLon at = scene_.VesselPositionAt(i, time_s);
    targets.back()["lat_deg"] = at.lat_deg;
    targets.back()["lon_deg"] = at.lon_deg;
    if (spec.ais) targets.back()["mmsi"] = spec.ais->mmsi;
  }
  const OwnShipPose own = scene_.OwnShipAt(time_s);
  const LatLon own_at = scene_.OwnPositionAt(time_s);
  const json truth = {{"frame", frame},
                      {"time_s", time_s},
                      {"own_ship",
                       {{"roll_deg", att.roll_deg},
                        {"pitch_deg", att.pitch_deg},
                        {"speed_kn", own.speed_kn},
                        {"heading_deg", own.heading_deg},
                        {"cog_deg", own.cog_deg},
                        {"rot_deg_per_min", own.rot_deg_per_min},
                        {"lat_deg", own_at.lat_deg},
                        {"lon_deg", own_at.lon_deg}}},
                      {"cameras", cameras},
                      {"targets", targets}};
  out.truth_json = truth.dump();
  return out;
}

std::vector<std::array<cv::Mat, 2>> StereoSimulator::RenderHullTemplates() const {
  const Scenario& sc = scene_.scenario();
  const StereoRig& rig = scene_.rig();
  std::vector<std::array<cv::Mat, 2>> templates(rig.hull_points.size());
  if (rig.hull_points.empty()) return templates;
  const Attitude level;
  const std::vector<PlacedBoard> boards = PlaceHullMarkers(sc.rig.hull_markers, level);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int c = static_cast<int>(side);
    const RigCamera& rig_camera = rig.camera(side);
    const Camera camera = rig_camera.InWorld(level);
    std::vector<VesselPose> poses;
    for (size_t i = 0; i < scene_.vessels().size(); ++i) poses.push_back(scene_.VesselAt(i, 0.0));
    const SeaSkyShader shader(sc.environment, sc.seed, 0, c, 0.0);
    const ViewRenderer& renderer = side == Side::kLeft ? left_ : right_;
    RenderScratch scratch;
    const cv::Mat image = renderer
                              .Render(scene_, poses, camera, shader, gain_[c],
                                      sc.rig.camera.blur_px, 0.0, 0, boards, &scratch)
                              .image;
    for (size_t k = 0; k < rig.hull_points.size(); ++k) {
      const HullPoint& point = rig.hull_points[k];
      const HullPoint::View& view = side == Side::kLeft ? point.left : point.right;
      if (!view.seen) continue;
      const int half = HullTemplateHalfPx(rig_camera, sc.rig.hull_markers[k]);
      templates[k][c] = image(HullTemplateRect(view.pixel, half)).clone();
    }
  }
  return templates;
}

}  // namespace lookout
