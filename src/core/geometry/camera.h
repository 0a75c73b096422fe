#pragma once

#include <optional>

#include <Eigen/Core>

namespace lookout {

// Intrinsic parameters of Eq. (2-3) to (2-7), in pixels.
struct Intrinsics {
  double alpha_u = 1000.0;  // horizontal scale factor
  double alpha_v = 1000.0;  // vertical scale factor
  double beta = 0.0;        // skew
  double u0 = 0.0;          // principal point
  double v0 = 0.0;
  int width_px = 0;
  int height_px = 0;

  // Square pixels, principal point at the image centre, horizontal field of view hfov_deg.
  static Intrinsics FromHfov(int width_px, int height_px, double hfov_deg);
  Eigen::Matrix3d K() const;  // Eq. (2-6)
  double HfovDeg() const;
  // Throws lookout::Error naming the bad field.
  void Check() const;
};

// Lens distortion, applied to normalised image coordinates (x, y) = (xc/zc, yc/zc).
enum class DistortionModel {
  kNone,
  // Dissertation, Eq. (2-31) to (2-36): the corrected point is the observed one scaled by
  // (1 + k1 r^2 + k2 r^4), r measured on the observed point.
  kRadialCorrective,
  // OpenCV's 5-parameter model: observed = ideal (1 + k1 r^2 + k2 r^4 + k3 r^6) + tangential.
  kOpenCV,
};

// "none", "radial_corrective", "opencv": the rig file's names.
const char* DistortionModelName(DistortionModel model);

struct Distortion {
  DistortionModel model = DistortionModel::kNone;
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

  bool IsNone() const;
  // Ideal (pinhole) normalised point -> where the lens puts it.
  Eigen::Vector2d Distort(const Eigen::Vector2d& ideal) const;
  // Observed normalised point -> ideal one. Inverse of Distort() to 1e-12 within the image.
  Eigen::Vector2d Undistort(const Eigen::Vector2d& observed) const;
};

// A calibrated camera placed in some frame ("world" below; any frame works): projection
// P = K R [I | -T] of Eq. (2-11), with R = camera_from_world and T = the centre in world.
class Camera {
 public:
  Camera() = default;
  Camera(const Intrinsics& intrinsics, const Distortion& distortion,
         const Eigen::Matrix3d& camera_from_world, const Eigen::Vector3d& center_world);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Distortion& distortion() const { return distortion_; }
  const Eigen::Matrix3d& camera_from_world() const { return camera_from_world_; }
  const Eigen::Vector3d& center_world() const { return center_world_; }

  // Eq. (2-11): the 3x4 projection matrix (no distortion).
  Eigen::Matrix<double, 3, 4> ProjectionMatrix() const;
  // Pixel of a world point, lens distortion included; nullopt when it lies behind the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_world) const;
  // Unit ray direction in world through a pixel (distortion removed), Eq. (2-7).
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel) const;
  // Normalised ideal coordinates of a pixel (distortion removed).
  Eigen::Vector2d PixelToNormalized(const Eigen::Vector2d& pixel) const;
  // Pixel of normalised ideal coordinates (distortion applied).
  Eigen::Vector2d NormalizedToPixel(const Eigen::Vector2d& normalized) const;

 private:
  Intrinsics intrinsics_;
  Distortion distortion_;
  Eigen::Matrix3d camera_from_world_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d center_world_ = Eigen::Vector3d::Zero();
};

// K, R and T recovered from a projection matrix by Eq. (2-23) to (2-30).
struct ProjectionParts {
  Intrinsics intrinsics;              // width and height are left 0
  Eigen::Matrix3d camera_from_world;  // R of Eq. (2-11)
  Eigen::Vector3d center_world;       // T
};

// Eq. (2-23) to (2-30). The overall sign of P is chosen so that det(R) has the sign given by
// `rotation_determinant` (-1 for our world frame, whose handedness differs from the camera's;
// +1 for a frame of the camera's handedness). The dissertation's Eq. (2-28) drops β² under the
// root; here it is kept, so skewed cameras come back exactly.
ProjectionParts DecomposeProjection(const Eigen::Matrix<double, 3, 4>& p,
                                    double rotation_determinant = -1.0);

}  // namespace lookout
