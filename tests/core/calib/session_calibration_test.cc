// End to end on a simulated calibration session (core/sim/calibration_session.h): board images
// -> intrinsics; landmark clicks 1 px off, refined -> surveyed points -> each camera's pose;
// the rig against the simulator's truth. The figures are the goals.
#include "core/calib/board_calibration.h"
#include "core/calib/corner_refine.h"
#include "core/calib/point_calibration.h"
#include "core/calib/rig_calibration.h"
#include "core/geometry/error_model.h"
#include "core/geometry/rig_io.h"
#include "core/sim/calibration_session.h"
#include "core/sim/scenario.h"

#include <filesystem>

#include "calib_test_support.h"
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

fs::path RenderSession(const std::string& scenario_name, int views) {
  const fs::path dir = fs::temp_directory_path() /
                       ("lookout_session_calib_" + scenario_name + "_" + std::to_string(getpid()));
  const Scenario scenario =
      LoadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/resources/scenarios/calibration/" +
                   scenario_name + ".yaml");
  CalibrationSessionSpec spec;
  spec.views = views;
  spec.landmarks = 40;
  RenderCalibrationSession(scenario, spec, dir.string());
  return dir;
}

class SimulatedSession : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new fs::path(RenderSession("dissertation_rig", 12)); }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* SimulatedSession::dir_ = nullptr;

// Board, clicks and poses for both cameras of the session in `dir`; the goals on the rig.
void CalibrateSessionAndCheck(const fs::path* dir_) {
  const StereoRig truth = LoadRig((*dir_ / "rig_truth.yaml").string());
  const int width = truth.left.intrinsics.width_px, height = truth.left.intrinsics.height_px;
  int views_n = 0;
  while (fs::exists(
      *dir_ / "board" /
      ("left_" + std::string(views_n < 10 ? "0" : "") + std::to_string(views_n) + ".png")))
    ++views_n;
  const BoardSpec board = BoardSpec::Parse("9x6", 0.09);
  CameraCalibration cal[2];
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    const std::string name = SideName(side);
    const RigCamera& true_cam = truth.camera(side);
    // Intrinsics from the board images.
    std::vector<BoardView> views;
    for (int i = 0; i < views_n; ++i) {
      char file[32];
      std::snprintf(file, sizeof file, "%s_%02d.png", name.c_str(), i);
      views.push_back(DetectBoard(cv::imread((*dir_ / "board" / file).string()), board, {}, file));
    }
    const BoardCalibration bc = CalibrateBoard(views, board, {width, height});
    const double fx_error = bc.intrinsics.alpha_u / true_cam.intrinsics.alpha_u - 1;
    // Landmarks clicked 1 px off their centre, refined to the corner.
    const cv::Mat image = cv::imread((*dir_ / "landmarks" / (name + ".png")).string());
    const std::vector<SurveyedPoint> exact =
        LoadSurveyedPoints((*dir_ / "landmarks" / ("points_" + name + ".csv")).string());
    std::vector<SurveyedPoint> clicked;
    double click_err2 = 0;
    for (const SurveyedPoint& p : exact) {
      const auto refined = RefineCorner(image, p.pixel + Eigen::Vector2d(1.0, -0.8));
      if (!refined) continue;
      click_err2 += (*refined - p.pixel).squaredNorm();
      clicked.push_back({p.name, p.position_m, *refined});
    }
    const double click_rms = std::sqrt(click_err2 / clicked.size());
    cal[s] = CalibratePoseFromPoints(clicked, bc.intrinsics, bc.distortion);
    const double bearing_err = testing::CenterBearingErrorDeg(true_cam, cal[s].camera);
    const double position_err = (cal[s].camera.position_ship_m - true_cam.position_ship_m).norm();
    std::cout << name << ": board RMS " << bc.rms_px << " px over " << bc.views_used
              << " views, fx error " << 100 * fx_error << " %; " << clicked.size() << " of "
              << exact.size() << " landmarks refined, " << click_rms << " px RMS from the truth; "
              << "pose RMS " << cal[s].rms_px << " px, pointing yaw error " << bearing_err
              << " deg (1-sigma " << cal[s].sigma_center_bearing_deg << "), position error "
              << position_err << " m\n";
    EXPECT_LT(std::abs(fx_error), 0.01);
    EXPECT_GE(clicked.size(), exact.size() - 1);
    EXPECT_LT(click_rms, 0.1);
    EXPECT_LT(cal[s].rms_px, 0.3);
    EXPECT_LE(bearing_err, 0.01);
    EXPECT_LT(position_err, 0.5);
  }
  const StereoRig rig = ComposeRig(cal[0], cal[1]);
  const RigCalibrationReport report = ReportRig(cal[0], cal[1]);
  StereoErrorModel matching;
  matching.baseline_m = truth.BaselineM();
  matching.width_px = width;
  matching.hfov_deg = truth.left.intrinsics.HfovDeg();
  const double range_err = testing::CalibrationRangeErrorM(truth, rig, 2000.0);
  std::cout << "rig: baseline " << rig.BaselineM() << " m (truth " << truth.BaselineM()
            << "), range error at 2 km from the calibration " << range_err
            << " m, matching-limited " << matching.RangeErrorM(2000.0)
            << " m; reported 1-sigma at 2 NM " << report.at_2nm.calibration_m << " m\n";
  EXPECT_NEAR(rig.BaselineM(), truth.BaselineM(), 0.05);
  EXPECT_LE(range_err, 1.5 * matching.RangeErrorM(2000.0));
}

TEST_F(SimulatedSession, BoardThenSurveyedPointsGiveTheRig) { CalibrateSessionAndCheck(dir_); }

// The modern rig (1920x1080, 20°, 20 m): a board a few metres from a long lens leaves K off by
// ~5e-4, 0.16 px of pointing at 2 km; the surveyed points refine it (PoseOptions).
TEST(SimulatedModernSession, BoardThenSurveyedPointsGiveTheRig) {
  const fs::path dir = RenderSession("modern_rig", 6);
  CalibrateSessionAndCheck(&dir);
  fs::remove_all(dir);
}

// The dissertation's route on the same session: no board, K and k1, k2 from the surveyed points.
TEST_F(SimulatedSession, SurveyedPointsAloneGiveTheCamera) {
  const StereoRig truth = LoadRig((*dir_ / "rig_truth.yaml").string());
  const std::vector<SurveyedPoint> exact =
      LoadSurveyedPoints((*dir_ / "landmarks" / "points_left.csv").string());
  PointCalibrationOptions o;
  o.width_px = 720;
  o.height_px = 480;
  const CameraCalibration cal = CalibrateCameraFromPoints(exact, o);
  std::cout << "left from " << exact.size() << " exact points: RMS " << cal.rms_px << " px, k1 "
            << cal.camera.distortion.k1 << " k2 " << cal.camera.distortion.k2
            << " (truth -0.08, 0.02), pointing yaw error "
            << testing::CenterBearingErrorDeg(truth.left, cal.camera) << " deg\n";
  EXPECT_NEAR(cal.camera.distortion.k1, truth.left.distortion.k1,
              0.05 * std::abs(truth.left.distortion.k1));
  EXPECT_LT(cal.rms_px, 0.01);
  EXPECT_LT(testing::CenterBearingErrorDeg(truth.left, cal.camera), 0.001);
}

}  // namespace
}  // namespace lookout
