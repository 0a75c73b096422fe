#pragma once

#include <string>

#include "core/geometry/rig.h"

namespace lookout {

inline constexpr int kRigFormatVersion = 1;

// Rig calibration files (YAML, docs/ARCHITECTURE.md "Rig file"). Load throws lookout::Error
// naming the file and the field ("rig.yaml: cameras.left.alpha_u: missing ...").
StereoRig LoadRig(const std::string& path);
StereoRig ParseRig(const std::string& yaml_text, const std::string& file_label);
void SaveRig(const StereoRig& rig, const std::string& path);
std::string RigToYaml(const StereoRig& rig);

}  // namespace lookout
