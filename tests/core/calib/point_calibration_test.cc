// The issue's DLT goals on simulated surveyed points with 0.3 px noise: reprojection RMS close
// to the noise, yaw error at most 0.01°, range error at 2 km from the calibration no more than
// 1.5x the matching-limited error (Eq. 4-7, δ = 0.1 px).
#include "core/calib/point_calibration.h"

#include "core/calib/rig_calibration.h"
#include "core/geometry/error_model.h"
#include "core/util/check.h"

#include "calib_test_support.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::CalibrationRangeErrorM;
using testing::CalibrationTruthRig;
using testing::HarbourLandmarks;

constexpr double kNoisePx = 0.3;

PointCalibrationOptions Options(const RigCamera& cam) {
  PointCalibrationOptions o;
  o.width_px = cam.intrinsics.width_px;
  o.height_px = cam.intrinsics.height_px;
  return o;
}

struct Trial {
  double rms_px, yaw_err_deg[2], bearing_err_deg[2], range_err_2km_m, bearing_sigma_deg[2];
  RigCalibrationReport report;
};

Trial CalibrateBoth(const StereoRig& truth, int points, unsigned seed, bool pose_only) {
  Trial t{};
  CameraCalibration cal[2];
  double rms2 = 0;
  for (int s = 0; s < 2; ++s) {
    const RigCamera& cam = s == 0 ? truth.left : truth.right;
    const std::vector<SurveyedPoint> pts = HarbourLandmarks(cam, points, kNoisePx, seed + 17 * s);
    // The DLT's 11 parameters (the simulated lens has no distortion here; radial_distortion_test
    // covers k1, k2).
    PointCalibrationOptions o = Options(cam);
    o.estimate_distortion = false;
    cal[s] = pose_only ? CalibratePoseFromPoints(pts, cam.intrinsics, cam.distortion)
                       : CalibrateCameraFromPoints(pts, o);
    rms2 += cal[s].rms_px * cal[s].rms_px / 2;
    t.yaw_err_deg[s] = std::abs(cal[s].camera.phi_deg.y() - cam.phi_deg.y());
    t.bearing_err_deg[s] = testing::CenterBearingErrorDeg(cam, cal[s].camera);
    t.bearing_sigma_deg[s] = cal[s].sigma_center_bearing_deg;
  }
  t.rms_px = std::sqrt(rms2);
  const StereoRig calibrated = ComposeRig(cal[0], cal[1]);
  t.range_err_2km_m = CalibrationRangeErrorM(truth, calibrated, 2000.0);
  t.report = ReportRig(cal[0], cal[1]);
  return t;
}

double MatchingLimitedErrorM(const StereoRig& rig, double range_m) {
  StereoErrorModel m;
  m.baseline_m = rig.BaselineM();
  m.hfov_deg = rig.left.intrinsics.HfovDeg();
  m.width_px = rig.left.intrinsics.width_px;
  m.match_error_px = 0.1;
  return m.RangeErrorM(range_m);
}

TEST(CalibrateCameraFromPoints, NoiseFreePointsGiveTheCameraBack) {
  const StereoRig truth = CalibrationTruthRig();
  const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 30, 0.0, 5);
  PointCalibrationOptions o = Options(truth.left);
  o.estimate_distortion = false;
  const CameraCalibration cal = CalibrateCameraFromPoints(pts, o);
  EXPECT_LT(cal.rms_px, 1e-6);
  EXPECT_LT((cal.camera.phi_deg - truth.left.phi_deg).norm(), 1e-6);
  EXPECT_LT((cal.camera.position_ship_m - truth.left.position_ship_m).norm(), 1e-5);
  EXPECT_NEAR(cal.camera.intrinsics.alpha_u, truth.left.intrinsics.alpha_u, 1e-5);
}

// Runs `trials` calibrations of both cameras and checks the issue's goals: RMS close to the
// noise, the pointing yaw (centre-ray bearing) within 0.01° RMS, and the RMS over trials of the
// range error at 2 km that the calibration causes within 1.5x the matching-limited error.
void CheckGoals(int points, bool pose_only, unsigned seed0, int parameters) {
  const StereoRig truth = CalibrationTruthRig();
  const double matching = MatchingLimitedErrorM(truth, 2000.0);
  double worst_bearing = 0, bearing2 = 0, worst_yaw = 0, range2 = 0, rms_sum = 0, predicted2 = 0;
  const int trials = 10;
  for (int i = 0; i < trials; ++i) {
    const Trial t = CalibrateBoth(truth, points, seed0 + i, pose_only);
    worst_bearing = std::max({worst_bearing, t.bearing_err_deg[0], t.bearing_err_deg[1]});
    bearing2 += (t.bearing_err_deg[0] * t.bearing_err_deg[0] +
                 t.bearing_err_deg[1] * t.bearing_err_deg[1]) /
                (2 * trials);
    worst_yaw = std::max({worst_yaw, t.yaw_err_deg[0], t.yaw_err_deg[1]});
    range2 += t.range_err_2km_m * t.range_err_2km_m / trials;
    rms_sum += t.rms_px / trials;
    const double predicted =
        t.report.at_2nm.calibration_m * std::pow(2000 / t.report.at_2nm.range_m, 2);
    predicted2 += predicted * predicted / trials;
  }
  std::cout << (pose_only ? "PnP (K known), " : "DLT + refinement, ") << points
            << " points/camera, 0.3 px: RMS " << rms_sum << " px; pointing yaw error RMS "
            << std::sqrt(bearing2) << " deg, worst " << worst_bearing << " deg (phi_y alone "
            << worst_yaw << " deg); range error at 2 km "
            << "from calibration RMS " << std::sqrt(range2) << " m (predicted "
            << std::sqrt(predicted2) << " m) vs matching-limited " << matching << " m\n";
  // 2n residuals, p parameters: the 2-D RMS is √2 σ √(1 - p / 2n).
  const double expected = kNoisePx * std::sqrt(2.0) * std::sqrt(1.0 - parameters / (2.0 * points));
  EXPECT_GT(rms_sum, 0.85 * expected);
  EXPECT_LT(rms_sum, 1.15 * expected);
  // One calibration's expected error (RMS over calibrations); the worst of 20 is ~2.5 σ.
  EXPECT_LE(std::sqrt(bearing2), 0.01);
  EXPECT_LE(std::sqrt(range2), 1.5 * matching);
  // The reported uncertainty must describe the real error (within a factor of 2).
  EXPECT_GT(std::sqrt(predicted2), 0.5 * std::sqrt(range2));
  EXPECT_LT(std::sqrt(predicted2), 2.0 * std::sqrt(range2));
}

TEST(CalibrateCameraFromPoints, IssueGoalsWithSurveyedPointsOnly) {
  CheckGoals(40, false, 100, 10);
}

TEST(CalibratePoseFromPoints, IssueGoalsWithKnownIntrinsics) { CheckGoals(40, true, 300, 6); }

TEST(CalibrateCameraFromPoints, FlagsAndDropsAMisclickedPoint) {
  const StereoRig truth = CalibrationTruthRig();
  std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 30, kNoisePx, 21);
  pts[9].pixel += Eigen::Vector2d(6.0, -4.0);  // clicked the wrong corner
  const CameraCalibration cal = CalibrateCameraFromPoints(pts, Options(truth.left));
  EXPECT_EQ(cal.outliers, 1);
  EXPECT_TRUE(cal.residuals[9].outlier);
  EXPECT_GT(cal.residuals[9].error_px, 5.0);
  EXPECT_LT(cal.rms_px, 1.2 * kNoisePx);
  EXPECT_LT(testing::CenterBearingErrorDeg(truth.left, cal.camera), 0.01);
}

TEST(ReportRig, UncertaintyMatchesTheMeasuredErrorSpread) {
  // The reported σ of the centre-ray bearing must describe the scatter of the real errors:
  // across trials the normalised error (error / σ) has an RMS near 1.
  const StereoRig truth = CalibrationTruthRig();
  const Camera t = truth.left.InShip();
  const Eigen::Vector2d centre(359.5, 239.5);
  const Eigen::Vector3d d0 = t.Unproject(centre);
  double sum = 0;
  const int trials = 30;
  for (int i = 0; i < trials; ++i) {
    const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 25, kNoisePx, 500 + i);
    const CameraCalibration cal = CalibratePoseFromPoints(pts, truth.left.intrinsics, {});
    const Eigen::Vector3d d = cal.camera.InShip().Unproject(centre);
    const double err = (std::atan2(d.x(), d.z()) - std::atan2(d0.x(), d0.z())) * 180 / M_PI;
    sum += (err / cal.sigma_center_bearing_deg) * (err / cal.sigma_center_bearing_deg);
  }
  const double z_rms = std::sqrt(sum / trials);
  std::cout << "normalised bearing error RMS " << z_rms << "\n";
  EXPECT_GT(z_rms, 0.6);
  EXPECT_LT(z_rms, 1.5);
}

TEST(CalibrateCameraFromPoints, ChecksItsOptions) {
  const StereoRig truth = CalibrationTruthRig();
  const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 10, 0.0, 1);
  PointCalibrationOptions o;
  EXPECT_THROW(CalibrateCameraFromPoints(pts, o), Error);  // no image size
}

}  // namespace
}  // namespace lookout
