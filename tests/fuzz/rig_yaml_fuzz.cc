// Rig calibration files (calibration.yaml, rig.yaml) and one camera's calibration file: an
// accepted rig writes back to YAML that reads as the same rig.

#include "core/calib/camera_file.h"
#include "core/geometry/rig_io.h"

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::StereoRig rig;
  if (lookout::fuzz::AcceptedOrNamed([&] { rig = lookout::ParseRig(text, "fuzz.yaml"); })) {
    const std::string yaml = lookout::RigToYaml(rig);
    lookout::StereoRig again;
    LOOKOUT_FUZZ_EXPECT(
        lookout::fuzz::AcceptedOrNamed([&] { again = lookout::ParseRig(yaml, "written.yaml"); }));
    LOOKOUT_FUZZ_EXPECT(lookout::RigToYaml(again) == yaml);
  }
  lookout::fuzz::AcceptedOrNamed([&] { lookout::ParseCameraFile(text, "camera.yaml"); });
  return 0;
}
