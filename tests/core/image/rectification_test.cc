#include "core/image/rectification.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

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
      original.at<cv::Vec3b>(v, u) = cv::Vec3b::all(cv::saturate_cast<uchar>(250 * std::exp(-r2 / 18.0)));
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

}  // namespace
}  // namespace lookout
