#include "core/calib/camera_file.h"

#include "core/geometry/rig_io.h"
#include "core/util/check.h"
#include "core/util/yaml_fields.h"

#include <fstream>

#include <yaml-cpp/yaml.h>

namespace lookout {
namespace {

constexpr int kCameraFormatVersion = 1;

void WriteVector(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z()
      << YAML::EndSeq;
}

Eigen::Vector3d ReadVector(const YamlFields& f, const char* key) {
  if (!f.Has(key)) return Eigen::Vector3d::Zero();
  const std::vector<double> v = f.Doubles(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

CameraFile LoadCameraFile(const std::string& path) {
  return ParseCameraFile(ReadTextFile(path, "camera calibration file"), path);
}

CameraFile ParseCameraFile(const std::string& yaml_text, const std::string& path) {
  const YAML::Node root = ParseYamlText(yaml_text, path);
  const YamlFields top(root, path, "");
  top.RejectUnknown({"format_version", "camera", "calibration"});
  const int version = top.Int("format_version", -1, -1, 1000);
  if (version == -1) top.Fail("format_version", "missing (this program writes version 1)");
  if (version > kCameraFormatVersion) top.Fail("format_version", "is newer than this program");
  CameraFile file;
  file.camera = ReadRigCamera(top.Map("camera"));
  try {
    file.camera.intrinsics.Check();
  } catch (const Error& e) {
    throw Error(path + ": camera: " + e.what());
  }
  const YamlFields cal = top.MapOrEmpty("calibration");
  cal.RejectUnknown({"method", "has_pose", "rms_px", "observations", "sigma_phi_deg",
                     "sigma_position_m", "sigma_center_bearing_deg"});
  file.method = cal.String("method", "");
  file.has_pose = cal.String("has_pose", "false") == "true";
  file.rms_px = cal.Double("rms_px", 0.0);
  file.observations = cal.Int("observations", 0, 0, 100000000);
  file.sigma_phi_deg = ReadVector(cal, "sigma_phi_deg");
  file.sigma_position_m = ReadVector(cal, "sigma_position_m");
  file.sigma_center_bearing_deg = cal.Double("sigma_center_bearing_deg", 0.0);
  return file;
}

void SaveCameraFile(const CameraFile& file, const std::string& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment(
      "Lookout camera calibration (one camera). Pose in the ship frame: X "
      "starboard, Y up, Z ahead.");
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kCameraFormatVersion;
  out << YAML::Key << "camera" << YAML::Value;
  WriteRigCamera(out, file.camera);
  out << YAML::Key << "calibration" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << file.method;
  out << YAML::Key << "has_pose" << YAML::Value << (file.has_pose ? "true" : "false");
  out << YAML::Key << "rms_px" << YAML::Value << file.rms_px;
  out << YAML::Key << "observations" << YAML::Value << file.observations;
  if (file.has_pose) {
    WriteVector(out, "sigma_phi_deg", file.sigma_phi_deg);
    WriteVector(out, "sigma_position_m", file.sigma_position_m);
    out << YAML::Key << "sigma_center_bearing_deg" << YAML::Value << file.sigma_center_bearing_deg;
  }
  out << YAML::EndMap << YAML::EndMap;
  std::ofstream f(path);
  if (!f) throw Error(path + ": cannot write the camera calibration file");
  f << out.c_str() << "\n";
  if (!f) throw Error(path + ": write failed (disk full?)");
}

CameraFile CameraFileFrom(const CameraCalibration& c) {
  CameraFile file;
  file.camera = c.camera;
  file.has_pose = true;
  file.method = c.method;
  file.rms_px = c.rms_px;
  file.observations = static_cast<int>(c.residuals.size()) - c.outliers;
  file.sigma_phi_deg = c.sigma_phi_deg;
  file.sigma_position_m = c.sigma_position_m;
  file.sigma_center_bearing_deg = c.sigma_center_bearing_deg;
  return file;
}

CameraCalibration CalibrationFrom(const CameraFile& file) {
  CameraCalibration c;
  c.camera = file.camera;
  c.method = file.method;
  c.rms_px = file.rms_px;
  c.sigma_phi_deg = file.sigma_phi_deg;
  c.sigma_position_m = file.sigma_position_m;
  c.sigma_center_bearing_deg = file.sigma_center_bearing_deg;
  return c;
}

}  // namespace lookout
