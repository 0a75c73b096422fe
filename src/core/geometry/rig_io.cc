#include "core/geometry/rig_io.h"

#include "core/util/check.h"
#include "core/util/yaml_fields.h"

#include <fstream>

#include <yaml-cpp/yaml.h>

namespace lookout {
namespace {

Distortion ReadDistortion(const YamlFields& f) {
  f.RejectUnknown({"model", "k1", "k2", "p1", "p2", "k3"});
  Distortion d;
  const std::string model = f.String("model", "none");
  if (model == "none") {
    d.model = DistortionModel::kNone;
  } else if (model == "radial_corrective") {
    d.model = DistortionModel::kRadialCorrective;
  } else if (model == "opencv") {
    d.model = DistortionModel::kOpenCV;
  } else {
    f.Fail("model", "must be none, radial_corrective or opencv, got '" + model + "'");
  }
  d.k1 = f.Double("k1", 0.0);
  d.k2 = f.Double("k2", 0.0);
  d.p1 = f.Double("p1", 0.0);
  d.p2 = f.Double("p2", 0.0);
  d.k3 = f.Double("k3", 0.0);
  return d;
}

Eigen::Vector3d ReadVector3(const YamlFields& f, const char* key) {
  const std::vector<double> v = f.Doubles(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

RigCamera ReadRigCamera(const YamlFields& f) {
  f.RejectUnknown({"width_px", "height_px", "alpha_u", "alpha_v", "beta", "u0", "v0", "distortion",
                   "position_ship_m", "phi_deg"});
  RigCamera cam;
  Intrinsics& in = cam.intrinsics;
  if (!f.Has("width_px")) f.Fail("width_px", "missing");
  if (!f.Has("height_px")) f.Fail("height_px", "missing");
  in.width_px = f.Int("width_px", 0, 1, 100000);
  in.height_px = f.Int("height_px", 0, 1, 100000);
  in.alpha_u = f.Double("alpha_u");
  in.alpha_v = f.Double("alpha_v");
  in.beta = f.Double("beta", 0.0);
  in.u0 = f.Double("u0");
  in.v0 = f.Double("v0");
  if (in.alpha_u <= 0) f.Fail("alpha_u", "must be positive");
  if (in.alpha_v <= 0) f.Fail("alpha_v", "must be positive");
  cam.distortion = ReadDistortion(f.MapOrEmpty("distortion"));
  cam.position_ship_m = ReadVector3(f, "position_ship_m");
  cam.phi_deg = f.Has("phi_deg") ? ReadVector3(f, "phi_deg") : Eigen::Vector3d::Zero();
  return cam;
}

namespace {

HullPoint::View ReadView(const YamlFields& f) {
  f.RejectUnknown({"u_px", "v_px", "template"});
  HullPoint::View view;
  view.seen = true;
  view.pixel = Eigen::Vector2d(f.Double("u_px"), f.Double("v_px"));
  view.template_file = f.String("template", "");
  return view;
}

}  // namespace

void WriteRigCamera(YAML::Emitter& out, const RigCamera& cam) {
  const Intrinsics& in = cam.intrinsics;
  out << YAML::BeginMap;
  out << YAML::Key << "width_px" << YAML::Value << in.width_px;
  out << YAML::Key << "height_px" << YAML::Value << in.height_px;
  out << YAML::Key << "alpha_u" << YAML::Value << in.alpha_u;
  out << YAML::Key << "alpha_v" << YAML::Value << in.alpha_v;
  out << YAML::Key << "beta" << YAML::Value << in.beta;
  out << YAML::Key << "u0" << YAML::Value << in.u0;
  out << YAML::Key << "v0" << YAML::Value << in.v0;
  const Distortion& d = cam.distortion;
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << DistortionModelName(d.model);
  out << YAML::Key << "k1" << YAML::Value << d.k1 << YAML::Key << "k2" << YAML::Value << d.k2;
  out << YAML::Key << "p1" << YAML::Value << d.p1 << YAML::Key << "p2" << YAML::Value << d.p2;
  out << YAML::Key << "k3" << YAML::Value << d.k3 << YAML::EndMap;
  const auto vec = [&out](const char* key, const Eigen::Vector3d& v) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y()
        << v.z() << YAML::EndSeq;
  };
  vec("position_ship_m", cam.position_ship_m);
  vec("phi_deg", cam.phi_deg);
  out << YAML::EndMap;
}

StereoRig ParseRig(const std::string& yaml_text, const std::string& file_label) {
  const YAML::Node root = ParseYamlText(yaml_text, file_label);
  const YamlFields top(root, file_label, "");
  top.RejectUnknown({"format_version", "name", "cameras", "hull_points"});
  const int version = top.Int("format_version", -1, -1, 1000);
  if (version == -1) top.Fail("format_version", "missing (this program writes version 1)");
  if (version > kRigFormatVersion) {
    top.Fail("format_version", "is " + std::to_string(version) + ", newer than this program (" +
                                   std::to_string(kRigFormatVersion) + "): update Lookout");
  }
  StereoRig rig;
  rig.name = top.String("name", "rig");
  const YamlFields cameras = top.Map("cameras");
  cameras.RejectUnknown({"left", "right"});
  rig.left = ReadRigCamera(cameras.Map("left"));
  rig.right = ReadRigCamera(cameras.Map("right"));
  for (const YamlFields& f : top.List("hull_points")) {
    f.RejectUnknown({"name", "position_ship_m", "left", "right"});
    HullPoint point;
    point.name = f.String("name");
    point.position_ship_m = ReadVector3(f, "position_ship_m");
    if (f.Has("left")) point.left = ReadView(f.Map("left"));
    if (f.Has("right")) point.right = ReadView(f.Map("right"));
    rig.hull_points.push_back(point);
  }
  try {
    rig.Check();
  } catch (const Error& e) {
    throw Error(file_label + ": " + e.what());
  }
  return rig;
}

StereoRig LoadRig(const std::string& path) {
  return ParseRig(ReadTextFile(path, "rig calibration file"), path);
}

std::string RigToYaml(const StereoRig& rig) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment(
      "Lookout stereo rig calibration. Ship frame: X starboard, Y up, Z ahead,"
      " origin on the waterline below the rig centre.");
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kRigFormatVersion;
  out << YAML::Key << "name" << YAML::Value << rig.name;
  out << YAML::Key << "cameras" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "left" << YAML::Value;
  WriteRigCamera(out, rig.left);
  out << YAML::Key << "right" << YAML::Value;
  WriteRigCamera(out, rig.right);
  out << YAML::EndMap;
  if (!rig.hull_points.empty()) {
    out << YAML::Key << "hull_points" << YAML::Value << YAML::BeginSeq;
    for (const HullPoint& p : rig.hull_points) {
      out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
      out << YAML::Key << "position_ship_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << p.position_ship_m.x() << p.position_ship_m.y() << p.position_ship_m.z()
          << YAML::EndSeq;
      for (Side side : {Side::kLeft, Side::kRight}) {
        const HullPoint::View& v = side == Side::kLeft ? p.left : p.right;
        if (!v.seen) continue;
        out << YAML::Key << SideName(side) << YAML::Value << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "u_px" << YAML::Value << v.pixel.x();
        out << YAML::Key << "v_px" << YAML::Value << v.pixel.y();
        if (!v.template_file.empty())
          out << YAML::Key << "template" << YAML::Value << v.template_file;
        out << YAML::EndMap;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveRig(const StereoRig& rig, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write the rig calibration file");
  out << RigToYaml(rig);
  if (!out) throw Error(path + ": write failed (disk full?)");
}

}  // namespace lookout
