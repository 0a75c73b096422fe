#pragma once

#include "core/geometry/rig.h"

#include <string>

namespace YAML {
class Emitter;
}

namespace lookout {

class YamlFields;

inline constexpr int kRigFormatVersion = 1;

// Rig calibration files (YAML, docs/ARCHITECTURE.md "Rig file"). Load throws lookout::Error
// naming the file and the field ("rig.yaml: cameras.left.alpha_u: missing ...").
StereoRig LoadRig(const std::string& path);
StereoRig ParseRig(const std::string& yaml_text, const std::string& file_label);
void SaveRig(const StereoRig& rig, const std::string& path);
std::string RigToYaml(const StereoRig& rig);

// One camera block of a rig file (also the camera files of core/calib/camera_file.h).
RigCamera ReadRigCamera(const YamlFields& fields);
void WriteRigCamera(YAML::Emitter& out, const RigCamera& camera);

}  // namespace lookout
