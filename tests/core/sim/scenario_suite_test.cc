// The evaluation suite (resources/scenarios/suite): every file loads, runs on the dissertation's
// rig, lasts long enough for the settled metrics, and keeps its ships in view within 0.5-3 km.
#include "core/geometry/rotation.h"
#include "core/sim/scenario.h"
#include "core/sim/scene.h"
#include "core/util/resources.h"
#include "core/util/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> SuiteFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(ResourcePath("scenarios/suite"))) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ScenarioSuite, EveryFileLoadsOnTheDissertationsRig) {
  const std::vector<fs::path> files = SuiteFiles();
  EXPECT_GE(files.size(), 8u);
  const std::string readme =
      ReadTextFile(ResourcePath("scenarios/suite/README.md"), "suite README");
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario s =
        ParseScenario(ReadTextFile(file.string(), "scenario"), file.filename().string());
    EXPECT_EQ(s.rig.camera.width_px, 720);
    EXPECT_EQ(s.rig.camera.height_px, 480);
    EXPECT_DOUBLE_EQ(s.rig.camera.hfov_deg, 43.0);
    EXPECT_DOUBLE_EQ(s.rig.baseline_m, 8.14);
    EXPECT_DOUBLE_EQ(s.rig.height_m, 20.0);
    // 60 s after acquisition must exist, with some frames to spare.
    EXPECT_GE(s.duration_s, 75.0);
    EXPECT_LE(s.duration_s, 90.0);
    EXPECT_GE(s.fps, 5.0);
    EXPECT_FALSE(s.targets.empty());
    EXPECT_NE(readme.find(file.filename().string()), std::string::npos) << "not in the README";
  }
}

TEST(ScenarioSuite, ShipsStayInViewWithinThreeKilometres) {
  for (const fs::path& file : SuiteFiles()) {
    const Scenario s = LoadScenario(file.string());
    const SceneModel scene(s);
    const double half_view_deg = 0.5 * s.rig.camera.hfov_deg;
    for (size_t i = 0; i < s.targets.size(); ++i) {
      for (double t = 0.0; t <= s.duration_s; t += 1.0) {
        const VesselPose pose = scene.VesselAt(i, t);
        const double range_m = std::hypot(pose.position_world.x(), pose.position_world.z());
        const double bearing_deg =
            RadToDeg(std::atan2(pose.position_world.x(), pose.position_world.z()));
        ASSERT_GE(range_m, 500.0) << file.filename() << " " << s.targets[i].name << " at " << t
                                  << " s";
        ASSERT_LE(range_m, 3000.0)
            << file.filename() << " " << s.targets[i].name << " at " << t << " s";
        ASSERT_LT(std::abs(bearing_deg), half_view_deg)
            << file.filename() << " " << s.targets[i].name << " at " << t << " s";
      }
    }
  }
}

}  // namespace
}  // namespace lookout
