// The dissertation's iterative distortion estimate (Eq. 2-31 to 2-37, ch. 2.5.3).
#include "core/calib/radial_distortion.h"

#include "core/calib/point_calibration.h"

#include "calib_test_support.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::CalibrationTruthRig;
using testing::HarbourLandmarks;

Distortion Lens() {
  Distortion d;
  d.model = DistortionModel::kRadialCorrective;
  d.k1 = -0.2;  // about 19 px at the image corners, k2 another 4 px
  d.k2 = 0.08;
  return d;
}

TEST(EstimateRadialDistortion, SolvesEq237ForAKnownP) {
  // With the true P, one solve of Eq. (2-37) gives k1, k2 exactly (noise-free points).
  const StereoRig truth = CalibrationTruthRig(Lens());
  const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 40, 0.0, 3);
  DltResult exact;
  exact.projection = truth.left.InShip().ProjectionMatrix();
  exact.parts.intrinsics = truth.left.intrinsics;
  const Eigen::Vector2d k = EstimateRadialDistortion(pts, exact);
  EXPECT_NEAR(k(0), -0.2, 1e-9);
  EXPECT_NEAR(k(1), 0.08, 1e-9);
}

// Goal: the iteration converges to the simulator's k1 and k2 within 5 % (exact pixels: the
// iteration itself, not the noise, is under test here).
TEST(CalibrateWithRadialDistortion, ConvergesToTheSimulatorsK1K2) {
  const StereoRig truth = CalibrationTruthRig(Lens());
  for (unsigned seed : {9u, 10u, 11u}) {
    const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 60, 0.0, seed);
    const RadialDistortionResult r = CalibrateWithRadialDistortion(pts);
    std::cout << "k1 " << r.distortion.k1 << " k2 " << r.distortion.k2 << " after " << r.iterations
              << " iterations, RMS " << r.rms_history_px.front() << " -> "
              << r.rms_history_px.back() << " px\n";
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.distortion.k1, -0.2, 0.05 * 0.2) << "seed " << seed;
    EXPECT_NEAR(r.distortion.k2, 0.08, 0.05 * 0.08) << "seed " << seed;
    EXPECT_LT(r.rms_history_px.back(), 0.01);
    EXPECT_GT(r.iterations, 3) << "the DLT absorbs distortion: one pass cannot be enough";
  }
}

TEST(CalibrateCameraFromPoints, RefinesTheDistortionWithTheRest) {
  const StereoRig truth = CalibrationTruthRig(Lens());
  // With 0.3 px of noise the iteration's fixed point is biased (it never minimises the
  // reprojection error); the joint refinement brings the RMS to the noise and k1, k2 within
  // their reported uncertainty. k2 moves the corners by only 4 px, so 0.3 px of noise leaves
  // it uncertain by tens of percent even with 100 points.
  PointCalibrationOptions o;
  o.width_px = 720;
  o.height_px = 480;
  for (unsigned seed : {13u, 14u, 15u}) {
    const std::vector<SurveyedPoint> pts = HarbourLandmarks(truth.left, 100, 0.3, seed);
    const CameraCalibration cal = CalibrateCameraFromPoints(pts, o);
    std::cout << "refined k1 " << cal.camera.distortion.k1 << " ± " << cal.sigma_k12(0) << ", k2 "
              << cal.camera.distortion.k2 << " ± " << cal.sigma_k12(1) << ", RMS " << cal.rms_px
              << " px\n";
    EXPECT_NEAR(cal.camera.distortion.k1, -0.2, 3 * cal.sigma_k12(0));
    EXPECT_NEAR(cal.camera.distortion.k2, 0.08, 3 * cal.sigma_k12(1));
    EXPECT_LT(cal.sigma_k12(0), 0.1 * 0.2) << "k1 is determined to better than 10 %";
    EXPECT_LT(cal.rms_px, 0.3 * std::sqrt(2.0));  // 2-D error: √2 σ per axis
  }
}

}  // namespace
}  // namespace lookout
