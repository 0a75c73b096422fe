// Levenberg-Marquardt refinement of one camera on surveyed points projected through a known
// camera: convergence to it from a perturbed start, and its covariance against the spread of
// the estimates over noise draws.
#include "core/calib/camera_refine.h"

#include "core/util/random_draws.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "calib_test_support.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::CalibrationTruthRig;
using testing::HarbourLandmarks;

// The truth moved by a few tenths of a degree, decimetres, 1-2 % in scale and 4-5 px.
RigCamera Perturbed(const RigCamera& truth) {
  RigCamera c = truth;
  c.phi_deg += Eigen::Vector3d(0.3, -0.2, 0.25);
  c.position_ship_m += Eigen::Vector3d(0.5, -0.3, 0.4);
  c.intrinsics.alpha_u *= 1.02;
  c.intrinsics.alpha_v *= 0.985;
  c.intrinsics.u0 += 5.0;
  c.intrinsics.v0 -= 4.0;
  return c;
}

void ExpectCamerasEqual(const RigCamera& got, const RigCamera& truth) {
  EXPECT_LT((got.phi_deg - truth.phi_deg).norm(), 1e-6);
  EXPECT_LT((got.position_ship_m - truth.position_ship_m).norm(), 1e-5);
  EXPECT_NEAR(got.intrinsics.alpha_u, truth.intrinsics.alpha_u, 1e-4);
  EXPECT_NEAR(got.intrinsics.alpha_v, truth.intrinsics.alpha_v, 1e-4);
  EXPECT_NEAR(got.intrinsics.u0, truth.intrinsics.u0, 1e-4);
  EXPECT_NEAR(got.intrinsics.v0, truth.intrinsics.v0, 1e-4);
}

TEST(RefineCamera, ConvergesToTheTrueCameraFromAPerturbedStart) {
  // Exact pixels of 40 landmarks: pose and intrinsics back to the truth, residuals ~0.
  const RigCamera truth = CalibrationTruthRig().left;
  const std::vector<SurveyedPoint> points = HarbourLandmarks(truth, 40, 0.0, 5);
  const CameraCalibration cal = RefineCamera(points, Perturbed(truth), RefineOptions{});
  ExpectCamerasEqual(cal.camera, truth);
  EXPECT_LT(cal.rms_px, 1e-6);
  EXPECT_EQ(cal.residuals.size(), points.size());
  EXPECT_EQ(cal.method, "refined");
}

TEST(RefineCamera, RefinesRadialDistortionWhenAsked) {
  // A lens of k1 -0.2, k2 0.08 (Eq. 2-31), started without distortion: k1, k2 to 1e-6.
  Distortion lens;
  lens.model = DistortionModel::kRadialCorrective;
  lens.k1 = -0.2;
  lens.k2 = 0.08;
  const RigCamera truth = CalibrationTruthRig(lens).left;
  const std::vector<SurveyedPoint> points = HarbourLandmarks(truth, 60, 0.0, 6);
  RigCamera start = Perturbed(truth);
  start.distortion.k1 = start.distortion.k2 = 0.0;
  RefineOptions options;
  options.mask.radial = true;
  const CameraCalibration cal = RefineCamera(points, start, options);
  ExpectCamerasEqual(cal.camera, truth);
  EXPECT_NEAR(cal.camera.distortion.k1, -0.2, 1e-6);
  EXPECT_NEAR(cal.camera.distortion.k2, 0.08, 1e-6);
  EXPECT_LT(cal.rms_px, 1e-6);
}

TEST(RefineCamera, MaskKeepsFixedParametersAsGiven) {
  // Pose only, from the true intrinsics: those come back bit for bit, the pose to the truth.
  const RigCamera truth = CalibrationTruthRig().left;
  const std::vector<SurveyedPoint> points = HarbourLandmarks(truth, 30, 0.0, 7);
  RigCamera start = Perturbed(truth);
  start.intrinsics = truth.intrinsics;
  RefineOptions options;
  options.mask.intrinsics = false;
  const CameraCalibration cal = RefineCamera(points, start, options);
  EXPECT_EQ(cal.camera.intrinsics.alpha_u, truth.intrinsics.alpha_u);
  EXPECT_EQ(cal.camera.intrinsics.u0, truth.intrinsics.u0);
  EXPECT_EQ(cal.camera.intrinsics.v0, truth.intrinsics.v0);
  ExpectCamerasEqual(cal.camera, truth);
}

TEST(RefineCamera, CovarianceAgreesWithTheSpreadOverNoiseDraws) {
  // One set of 40 landmarks, 40 draws of 0.3 px pixel noise: for each of φ, the position and
  // the centre bearing, the RMS error against the truth is 0.5 to 2 times the mean reported σ
  // (40 draws estimate a spread to about 11 %).
  const RigCamera truth = CalibrationTruthRig().left;
  const std::vector<SurveyedPoint> exact = HarbourLandmarks(truth, 40, 0.0, 21);
  constexpr int kDraws = 40;
  constexpr double kNoisePx = 0.3;
  Eigen::Matrix<double, 7, 1> sum_sq_error = Eigen::Matrix<double, 7, 1>::Zero(),
                              sum_sigma = Eigen::Matrix<double, 7, 1>::Zero();
  for (int draw = 0; draw < kDraws; ++draw) {
    std::mt19937 rng(100 + draw);
    std::normal_distribution<double> noise(0.0, kNoisePx);
    std::vector<SurveyedPoint> points = exact;
    for (SurveyedPoint& p : points) p.pixel += DrawVector2(noise, rng);
    const CameraCalibration cal = RefineCamera(points, Perturbed(truth), RefineOptions{});
    Eigen::Matrix<double, 7, 1> error, sigma;
    error << cal.camera.phi_deg - truth.phi_deg, cal.camera.position_ship_m - truth.position_ship_m,
        testing::CenterBearingErrorDeg(truth, cal.camera);
    sigma << cal.sigma_phi_deg, cal.sigma_position_m, cal.sigma_center_bearing_deg;
    sum_sq_error += error.cwiseAbs2();
    sum_sigma += sigma;
  }
  const char* names[7] = {"phi_x", "phi_y", "phi_z", "x", "y", "z", "centre bearing"};
  for (int k = 0; k < 7; ++k) {
    const double rms = std::sqrt(sum_sq_error(k) / kDraws), mean_sigma = sum_sigma(k) / kDraws;
    std::printf("%-14s rms error %.3g, mean sigma %.3g, ratio %.2f\n", names[k], rms, mean_sigma,
                rms / mean_sigma);
    EXPECT_GT(rms / mean_sigma, 0.5) << names[k];
    EXPECT_LT(rms / mean_sigma, 2.0) << names[k];
  }
}

}  // namespace
}  // namespace lookout
