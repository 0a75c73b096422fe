#include "core/geometry/rig_io.h"

#include "core/util/check.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace lookout {
namespace {

StereoRig TestRig() {
  StereoRig rig = MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(720, 480, 43.0));
  rig.name = "test rig";
  rig.right.phi_deg = Eigen::Vector3d(0.01, -0.02, 0.003);
  rig.right.distortion = Distortion{DistortionModel::kOpenCV, -0.1, 0.01, 0.0, 0.0, 0.0};
  HullPoint p;
  p.name = "jack staff";
  p.position_ship_m = Eigen::Vector3d(0.0, 15.0, 60.0);
  p.left.seen = true;
  p.left.pixel = Eigen::Vector2d(400.25, 455.5);
  p.left.template_file = "hull/jack_staff_left.png";
  rig.hull_points.push_back(p);
  return rig;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseRig(yaml, "rig.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RigIo, SaveLoadRoundTrip) {
  const StereoRig rig = TestRig();
  const auto path = std::filesystem::temp_directory_path() / "lookout_rig_io_test.yaml";
  SaveRig(rig, path.string());
  const StereoRig back = LoadRig(path.string());
  EXPECT_EQ(back.name, rig.name);
  EXPECT_DOUBLE_EQ(back.BaselineM(), rig.BaselineM());
  EXPECT_DOUBLE_EQ(back.left.intrinsics.alpha_u, rig.left.intrinsics.alpha_u);
  EXPECT_EQ(back.right.phi_deg, rig.right.phi_deg);
  EXPECT_EQ(back.right.distortion.model, DistortionModel::kOpenCV);
  EXPECT_DOUBLE_EQ(back.right.distortion.k1, -0.1);
  ASSERT_EQ(back.hull_points.size(), 1u);
  EXPECT_EQ(back.hull_points[0].left.template_file, "hull/jack_staff_left.png");
  EXPECT_TRUE(back.hull_points[0].left.seen);
  EXPECT_FALSE(back.hull_points[0].right.seen);
  std::filesystem::remove(path);
}

TEST(RigIo, MissingFieldNamesFileAndField) {
  std::string yaml = RigToYaml(TestRig());
  const size_t at = yaml.find("alpha_u");
  yaml.replace(at, 7, "alpha_x");
  const std::string message = ErrorOf(yaml);
  EXPECT_NE(message.find("rig.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("cameras.left.alpha_x"), std::string::npos) << message;
}

TEST(RigIo, MissingVersionIsReported) {
  const std::string message = ErrorOf("cameras: {}\n");
  EXPECT_NE(message.find("format_version"), std::string::npos) << message;
}

TEST(RigIo, NonNumericValueIsReported) {
  std::string yaml = RigToYaml(TestRig());
  const size_t at = yaml.find("u0: ");
  yaml.replace(at, 4, "u0: abc #");
  const std::string message = ErrorOf(yaml);
  EXPECT_NE(message.find("cameras.left.u0"), std::string::npos) << message;
  EXPECT_NE(message.find("number"), std::string::npos) << message;
}

TEST(RigIo, AKeyThatIsNotTextIsReported) {
  // Found by fuzzing (tests/fuzz/findings/rig_yaml): yaml-cpp's own exception escaped.
  const std::string message = ErrorOf("format_version: 1\n? name: x\n");
  EXPECT_NE(message.find("rig.yaml: a key that is not text (line 2)"), std::string::npos)
      << message;
}

TEST(RigIo, MissingFileIsReported) {
  try {
    LoadRig("/nonexistent/rig.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.yaml"), std::string::npos);
  }
}

TEST(RigIo, CoincidentCamerasAreRejected) {
  StereoRig rig = TestRig();
  rig.right.position_ship_m = rig.left.position_ship_m;
  const std::string message = ErrorOf(RigToYaml(rig));
  EXPECT_NE(message.find("baseline"), std::string::npos) << message;
}

}  // namespace
}  // namespace lookout
