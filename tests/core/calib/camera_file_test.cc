#include "core/calib/camera_file.h"

#include "core/util/check.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(CameraFile, RoundTripsAndNamesMissingFields) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "lookout_camera_test.yaml").string();
  CameraFile f;
  f.camera.intrinsics = Intrinsics::FromHfov(1920, 1080, 20.0);
  f.camera.distortion.model = DistortionModel::kOpenCV;
  f.camera.distortion.k1 = -0.1;
  f.camera.position_ship_m = {-10, 25, 3};
  f.camera.phi_deg = {0.1, -0.2, 0.3};
  f.has_pose = true;
  f.method = "pnp";
  f.rms_px = 0.31;
  f.observations = 40;
  f.sigma_phi_deg = {0.001, 0.002, 0.003};
  f.sigma_center_bearing_deg = 0.004;
  SaveCameraFile(f, path);
  const CameraFile g = LoadCameraFile(path);
  EXPECT_EQ(g.camera.intrinsics.alpha_u, f.camera.intrinsics.alpha_u);
  EXPECT_EQ(g.camera.distortion.k1, -0.1);
  EXPECT_EQ(g.camera.position_ship_m, f.camera.position_ship_m);
  EXPECT_EQ(g.camera.phi_deg, f.camera.phi_deg);
  EXPECT_TRUE(g.has_pose);
  EXPECT_EQ(g.method, "pnp");
  EXPECT_EQ(g.observations, 40);
  EXPECT_EQ(g.sigma_phi_deg, f.sigma_phi_deg);
  EXPECT_EQ(g.sigma_center_bearing_deg, 0.004);
  {
    std::ofstream out(path);
    out << "format_version: 1\ncamera:\n  width_px: 640\n  height_px: 480\n  alpha_u: 500\n"
           "  u0: 320\n  v0: 240\n  position_ship_m: [0, 0, 0]\n";
  }
  try {
    LoadCameraFile(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("camera.alpha_v"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lookout
