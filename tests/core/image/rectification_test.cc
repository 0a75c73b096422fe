#include "core/image/rectification.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

StereoRig MisalignedRig() {
  StereoRig rig = MakeStandardRig(12.0, 18.0, Intrinsics::FromHfov(1280, 720, 35.0));
  rig.left.phi_deg = Eigen::Vector3d(0.4, -0.7, 0.25);
  rig.right.phi_deg = Eigen::Vector3d(-0.3, 0.5, -0.2);
  rig.right.position_ship_m += Eigen::Vector3d(0.0, 0.3, 0.2);  // not exactly level
  rig.left.distortion = Distortion{DistortionModel::kOpenCV, -0.12, 0.03, 0.0, 0.0, 0.0};
  rig.right.distortion = Distortion{DistortionModel::kRadialCorrective, 0.08, -0.01, 0, 0, 0};
  return rig;
}

TEST(StereoRectification, ScanLinesAreEpipolarLinesAndEq35Triangulates) {
  const StereoRig rig = MisalignedRig();
  const StereoRectification rect(rig);
  EXPECT_NEAR(rect.baseline_m(), rig.BaselineM(), 1e-12);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-200, 10, 1500), Eigen::Vector3d(150, 2, 600),
                                   Eigen::Vector3d(40, 30, 3000)}) {
    const Eigen::Vector2d l = *rig.left.InShip().Project(p);
    const Eigen::Vector2d r = *rig.right.InShip().Project(p);
    const Eigen::Vector2d lr = rect.ToRectified(Side::kLeft, l);
    const Eigen::Vector2d rr = rect.ToRectified(Side::kRight, r);
    EXPECT_NEAR(lr.y(), rr.y(), 1e-8);
    const Eigen::Vector3d back = rect.TriangulateShip(lr, lr.x() - rr.x());
    EXPECT_LT((back - p).norm(), 1e-6 * p.norm());
    EXPECT_LT((rect.ToOriginal(Side::kLeft, lr) - l).norm(), 1e-8);
    EXPECT_LT((rect.ToOriginal(Side::kRight, rr) - r).norm(), 1e-8);
  }
}

TEST(StereoRectification, RectifiedImageShowsAPointAtItsRectifiedPixel) {
  const StereoRig rig = MisalignedRig();
  const StereoRectification rect(rig);
  // A smooth blob in the original left image lands where ToRectified says.
  cv::Mat original(720, 1280, CV_8UC3, cv::Scalar::all(0));
  const Eigen::Vector2d at(801.3, 299.6);
  for (int v = 0; v < original.rows; ++v) {
    for (int u = 0; u < original.cols; ++u) {
      const double r2 = (u - at.x()) * (u - at.x()) + (v - at.y()) * (v - at.y());
      original.at<cv::Vec3b>(v, u) =
          cv::Vec3b::all(cv::saturate_cast<uchar>(250 * std::exp(-r2 / 18.0)));
    }
  }
  const cv::Mat rectified = rect.Rectify(Side::kLeft, original);
  const Eigen::Vector2d expected = rect.ToRectified(Side::kLeft, at);
  double su = 0, sv = 0, sw = 0;
  for (int v = int(expected.y()) - 12; v <= int(expected.y()) + 12; ++v) {
    for (int u = int(expected.x()) - 12; u <= int(expected.x()) + 12; ++u) {
      const double w = rectified.at<cv::Vec3b>(v, u)[0];
      su += w * u;
      sv += w * v;
      sw += w;
    }
  }
  EXPECT_NEAR(su / sw, expected.x(), 0.05);
  EXPECT_NEAR(sv / sw, expected.y(), 0.05);
}

// A camera turned at capture (vibration) is rectified into the calibrated rectified view: a
// ship point shows at the rectified pixel the calibration predicts, not where the turn put it.
TEST(StereoRectification, TurnedCameraIsRectifiedIntoTheCalibratedView) {
  const StereoRig rig = MisalignedRig();
  const StereoRectification rect(rig);
  const int w = rig.left.intrinsics.width_px, h = rig.left.intrinsics.height_px;
  for (Side side : {Side::kLeft, Side::kRight}) {
    RigCamera turned = rig.camera(side);
    turned.phi_deg += Eigen::Vector3d(0.3, -0.2, 0.4);
    const Eigen::Matrix3d turn =
        turned.CameraFromShip() * rig.camera(side).CameraFromShip().transpose();
    // An image whose value is a known smooth function of the pixel: remap is then exact to
    // its 1/32 px sampling grid.
    cv::Mat original(h, w, CV_32FC1);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) original.at<float>(v, u) = 0.5f * u + 0.25f * v;
    }
    cv::Mat out;
    rect.Rectify(side, original, cv::Range(0, h), turn, &out);
    double worst_px = 0.0;
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(-200, 10, 1500), Eigen::Vector3d(150, 2, 600),
                                     Eigen::Vector3d(40, 30, 3000)}) {
      // Where the turned camera really saw the point, and where the calibration expects it.
      const Eigen::Vector2d seen = *turned.InShip().Project(p);
      const Eigen::Vector2d expected =
          rect.ToRectified(side, *rig.camera(side).InShip().Project(p));
      ASSERT_TRUE(expected.y() > 1 && expected.y() < h - 2 && expected.x() > 1 &&
                  expected.x() < w - 2);
      const float value = out.at<float>(static_cast<int>(std::lround(expected.y())),
                                        static_cast<int>(std::lround(expected.x())));
      // The rectified pixel's value names the original pixel it came from; undo the rounding.
      const Eigen::Vector2d rounded(std::lround(expected.x()), std::lround(expected.y()));
      const Eigen::Vector2d original_of_rounded =
          seen + (rect.ToOriginal(side, rounded) - rect.ToOriginal(side, expected));
      worst_px = std::max(
          worst_px,
          std::abs(value - (0.5 * original_of_rounded.x() + 0.25 * original_of_rounded.y())) / 0.5);
    }
    // Without the turn the error would be ~7 px (0.4 deg at 2000 px focal length).
    EXPECT_LT(worst_px, 0.1) << SideName(side);
  }
}

}  // namespace
}  // namespace lookout
