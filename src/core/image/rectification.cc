#include "core/image/rectification.h"

#include "core/geometry/triangulation.h"
#include "core/util/check.h"

#include <algorithm>

#include <Eigen/Dense>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {

StereoRectification::StereoRectification(const StereoRig& rig) {
  rig.Check();
  const Eigen::Vector3d cl = rig.left.position_ship_m, cr = rig.right.position_ship_m;
  baseline_m_ = (cr - cl).norm();
  center_ship_m_ = 0.5 * (cl + cr);
  // Rows of rect_from_ship in ship coordinates. The ship frame's coordinates are left-handed
  // (Y up) while the camera's are right-handed (y down), so y = x cross z here.
  const Eigen::Matrix3d cam_from_ship[2] = {rig.left.CameraFromShip(), rig.right.CameraFromShip()};
  const Eigen::Vector3d x = (cr - cl).normalized();
  const Eigen::Vector3d mean_axis =
      (cam_from_ship[0].row(2).transpose() + cam_from_ship[1].row(2).transpose()).normalized();
  const Eigen::Vector3d y = x.cross(mean_axis).normalized();
  const Eigen::Vector3d z = y.cross(x);
  Eigen::Matrix3d rect_from_ship;
  rect_from_ship << x.transpose(), y.transpose(), z.transpose();
  ship_from_rect_ = rect_from_ship.transpose();

  const Intrinsics& l = rig.left.intrinsics;
  intrinsics_ = l;
  intrinsics_.alpha_u = intrinsics_.alpha_v =
      0.25 * (l.alpha_u + l.alpha_v + rig.right.intrinsics.alpha_u + rig.right.intrinsics.alpha_v);
  intrinsics_.beta = 0.0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    const RigCamera& cam = rig.camera(side);
    rect_from_camera_[s] = rect_from_ship * cam_from_ship[s].transpose();
    lens_[s] = Camera(cam.intrinsics, cam.distortion, Eigen::Matrix3d::Identity(),
                      Eigen::Vector3d::Zero());
    const int w = intrinsics_.width_px, h = intrinsics_.height_px;
    map_x_[s].create(h, w, CV_32FC1);
    map_y_[s].create(h, w, CV_32FC1);
    cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
      for (int v = rows.start; v < rows.end; ++v) {
        for (int u = 0; u < w; ++u) {
          const Eigen::Vector2d px = ToOriginal(side, Eigen::Vector2d(u, v));
          map_x_[s].at<float>(v, u) = static_cast<float>(px.x());
          map_y_[s].at<float>(v, u) = static_cast<float>(px.y());
        }
      }
    });
  }
}

Eigen::Vector2d StereoRectification::ToOriginal(Side side, const Eigen::Vector2d& r) const {
  const Eigen::Vector3d ray_rect((r.x() - intrinsics_.u0) / intrinsics_.alpha_u,
                                 (r.y() - intrinsics_.v0) / intrinsics_.alpha_v, 1.0);
  const Eigen::Vector3d ray = rect_from_camera_[int(side)].transpose() * ray_rect;
  return lens_[int(side)].NormalizedToPixel(ray.head<2>() / ray.z());
}

Eigen::Vector2d StereoRectification::ToRectified(Side side, const Eigen::Vector2d& original) const {
  // Eq. (3-3) / (3-4) on the undistorted normalised point, then the shared K.
  const Eigen::Vector2d n =
      NormalizePoint(rect_from_camera_[int(side)], lens_[int(side)].PixelToNormalized(original));
  return Eigen::Vector2d(intrinsics_.alpha_u * n.x() + intrinsics_.u0,
                         intrinsics_.alpha_v * n.y() + intrinsics_.v0);
}

void StereoRectification::Rectify(Side side, const cv::Mat& original, const cv::Range& rows,
                                  cv::Mat* out) const {
  const int s = static_cast<int>(side);
  LOOKOUT_CHECK(original.cols == intrinsics_.width_px && original.rows == intrinsics_.height_px)
      << SideName(side) << " image is " << original.cols << "x" << original.rows
      << " but the rig calibration is for " << intrinsics_.width_px << "x" << intrinsics_.height_px;
  if (out->size() != original.size() || out->type() != original.type()) {
    out->create(original.size(), original.type());
    out->setTo(cv::Scalar::all(0));
  }
  const cv::Range band(std::max(0, rows.start), std::min(original.rows, rows.end));
  if (band.empty()) return;
  cv::Mat target = out->rowRange(band);
  cv::remap(original, target, map_x_[s].rowRange(band), map_y_[s].rowRange(band), cv::INTER_LINEAR,
            cv::BORDER_CONSTANT);
}

void StereoRectification::Rectify(Side side, const cv::Mat& original, const cv::Range& rows,
                                  const Eigen::Matrix3d& turn, cv::Mat* out) const {
  if ((turn - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12) {
    Rectify(side, original, rows, out);
    return;
  }
  const int s = static_cast<int>(side);
  Rectify(side, original, cv::Range(0, 0), out);  // checks the size, allocates
  const cv::Range band(std::max(0, rows.start), std::min(original.rows, rows.end));
  if (band.empty()) return;
  // A rectified pixel p of the turned camera is the calibrated map's pixel H p, with
  // H = K R_rc turn R_rc^T K^-1 (R_rc: rect_from_camera): sample the maps there.
  const Eigen::Matrix3d k = intrinsics_.K();
  const Eigen::Matrix3d& rc = rect_from_camera_[s];
  const Eigen::Matrix3d h = k * rc * turn * rc.transpose() * k.inverse();
  const int w = intrinsics_.width_px;
  cv::Mat map_x(band.size(), w, CV_32FC1), map_y(band.size(), w, CV_32FC1);
  // Bilinear in double on the smooth calibrated maps (warpPerspective would quantise the
  // sampling position to 1/32 px).
  const auto sample = [w, this](const cv::Mat& map, double x, double y) {
    x = std::clamp(x, 0.0, w - 1.000001);
    y = std::clamp(y, 0.0, intrinsics_.height_px - 1.000001);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const double fx = x - x0, fy = y - y0;
    const float* r0 = map.ptr<float>(y0);
    const float* r1 = map.ptr<float>(y0 + 1);
    return static_cast<float>((1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
                              fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]));
  };
  cv::parallel_for_(cv::Range(band.start, band.end), [&](const cv::Range& part) {
    for (int v = part.start; v < part.end; ++v) {
      float* mx = map_x.ptr<float>(v - band.start);
      float* my = map_y.ptr<float>(v - band.start);
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d q = h * Eigen::Vector3d(u, v, 1.0);
        mx[u] = sample(map_x_[s], q.x() / q.z(), q.y() / q.z());
        my[u] = sample(map_y_[s], q.x() / q.z(), q.y() / q.z());
      }
    }
  });
  cv::Mat target = out->rowRange(band);
  cv::remap(original, target, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

cv::Mat StereoRectification::Rectify(Side side, const cv::Mat& original) const {
  cv::Mat out;
  Rectify(side, original, cv::Range(0, original.rows), &out);
  return out;
}

Eigen::Vector3d StereoRectification::TriangulateShip(const Eigen::Vector2d& left_rect_px,
                                                     double disparity_px) const {
  const double f = intrinsics_.alpha_u;
  const Eigen::Vector2d n_left((left_rect_px.x() - intrinsics_.u0) / f,
                               (left_rect_px.y() - intrinsics_.v0) / f);
  const Eigen::Vector2d n_right(n_left.x() - disparity_px / f, n_left.y());
  // Eq. (3-5) in the rectified frame, whose origin is midway between the cameras.
  return center_ship_m_ + ship_from_rect_ * TriangulateStandard(n_left, n_right, baseline_m_);
}

}  // namespace lookout
