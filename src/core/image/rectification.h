#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// The standard stereo configuration of ch. 2.6.3 for a rig: both cameras turned to one
// orientation (x along the baseline, z along their mean optical axis), sharing one square-pixel
// K, lens distortion removed. Scan lines are then epipolar lines and disparity is u_l - u_r.
class StereoRectification {
 public:
  StereoRectification() = default;
  explicit StereoRectification(const StereoRig& rig);

  const Intrinsics& intrinsics() const { return intrinsics_; }  // of both rectified images
  // One camera's own intrinsics (of its original image).
  const Intrinsics& camera_intrinsics(Side side) const { return lens_[int(side)].intrinsics(); }
  double baseline_m() const { return baseline_m_; }
  double focal_px() const { return intrinsics_.alpha_u; }
  // Ship coordinates from rectified-camera coordinates (origin midway between the cameras).
  const Eigen::Matrix3d& ship_from_rect() const { return ship_from_rect_; }
  const Eigen::Vector3d& center_ship_m() const { return center_ship_m_; }
  // Eq. (3-3), (3-4)'s R for one camera.
  const Eigen::Matrix3d& rect_from_camera(Side side) const { return rect_from_camera_[int(side)]; }

  // Rectifies rows [rows.start, rows.end) of an original image into `out` (same size as the
  // original; other rows left as they were). Bilinear, float maps: no 1/32 px quantisation.
  void Rectify(Side side, const cv::Mat& original, const cv::Range& rows, cv::Mat* out) const;
  cv::Mat Rectify(Side side, const cv::Mat& original) const;
  // The same for a camera that was turned at capture (vibration, hull flex: ch. 7.2.2) by
  // `turn` = camera_from_ship as measured times its calibrated transpose. The output is the
  // calibrated rectified view, so scan lines stay epipolar and Eq. (3-5) stays exact.
  void Rectify(Side side, const cv::Mat& original, const cv::Range& rows,
               const Eigen::Matrix3d& turn, cv::Mat* out) const;

  // A rectified pixel of one camera -> its pixel in the original image, and back.
  Eigen::Vector2d ToOriginal(Side side, const Eigen::Vector2d& rectified_px) const;
  Eigen::Vector2d ToRectified(Side side, const Eigen::Vector2d& original_px) const;

  // Eq. (3-5) for a rectified left pixel and its disparity: the point in the ship frame.
  Eigen::Vector3d TriangulateShip(const Eigen::Vector2d& left_rect_px, double disparity_px) const;

 private:
  Intrinsics intrinsics_;
  double baseline_m_ = 0.0;
  Eigen::Matrix3d ship_from_rect_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d center_ship_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rect_from_camera_[2];
  Camera lens_[2];               // each camera's K and distortion, at the origin with no rotation
  cv::Mat map_x_[2], map_y_[2];  // CV_32FC1: original pixel for each rectified pixel
};

}  // namespace lookout
