#include "core/geometry/camera.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {

const char* DistortionModelName(DistortionModel model) {
  switch (model) {
    case DistortionModel::kNone:
      return "none";
    case DistortionModel::kRadialCorrective:
      return "radial_corrective";
    case DistortionModel::kOpenCV:
      return "opencv";
  }
  return "none";
}

Intrinsics Intrinsics::FromHfov(int width_px, int height_px, double hfov_deg) {
  LOOKOUT_CHECK(hfov_deg > 0.0 && hfov_deg < 180.0)
      << "horizontal field of view must be in (0, 180) degrees, got " << hfov_deg;
  Intrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  in.alpha_u = 0.5 * width_px / std::tan(0.5 * DegToRad(hfov_deg));
  in.alpha_v = in.alpha_u;
  // Pixel centres at integer coordinates: the image spans [-0.5, width - 0.5].
  in.u0 = 0.5 * (width_px - 1);
  in.v0 = 0.5 * (height_px - 1);
  in.Check();
  return in;
}

Eigen::Matrix3d Intrinsics::K() const {
  Eigen::Matrix3d k;
  k << alpha_u, beta, u0, 0, alpha_v, v0, 0, 0, 1;
  return k;
}

double Intrinsics::HfovDeg() const { return RadToDeg(2.0 * std::atan(0.5 * width_px / alpha_u)); }

void Intrinsics::Check() const {
  LOOKOUT_CHECK(std::isfinite(alpha_u) && alpha_u > 0)
      << "alpha_u must be positive, got " << alpha_u;
  LOOKOUT_CHECK(std::isfinite(alpha_v) && alpha_v > 0)
      << "alpha_v must be positive, got " << alpha_v;
  LOOKOUT_CHECK(std::isfinite(beta)) << "beta must be finite";
  LOOKOUT_CHECK(std::isfinite(u0) && std::isfinite(v0)) << "u0 and v0 must be finite";
  LOOKOUT_CHECK(width_px > 0 && height_px > 0)
      << "image size must be positive, got " << width_px << "x" << height_px;
}

bool Distortion::IsNone() const {
  return model == DistortionModel::kNone ||
         (k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0);
}

namespace {

// OpenCV's forward model.
Eigen::Vector2d OpenCVDistort(const Distortion& d, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

// Eq. (2-33): corrected = observed (1 + k1 r^2 + k2 r^4), r on the observed point.
Eigen::Vector2d RadialCorrect(const Distortion& d, const Eigen::Vector2d& observed) {
  const double r2 = observed.squaredNorm();
  return observed * (1.0 + d.k1 * r2 + d.k2 * r2 * r2);
}

// Solves forward(x) = target by Newton's method with a numerical Jacobian.
template <typename F>
Eigen::Vector2d InvertMap(const F& forward, const Eigen::Vector2d& target) {
  Eigen::Vector2d x = target;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d residual = forward(x) - target;
    if (residual.norm() < 1e-14) break;
    constexpr double kStep = 1e-7;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = (forward(x + Eigen::Vector2d(kStep, 0)) - forward(x)) / kStep;
    jacobian.col(1) = (forward(x + Eigen::Vector2d(0, kStep)) - forward(x)) / kStep;
    x -= jacobian.inverse() * residual;
  }
  return x;
}

}  // namespace

Eigen::Vector2d Distortion::Distort(const Eigen::Vector2d& ideal) const {
  if (IsNone()) return ideal;
  if (model == DistortionModel::kOpenCV) return OpenCVDistort(*this, ideal);
  return InvertMap([this](const Eigen::Vector2d& o) { return RadialCorrect(*this, o); }, ideal);
}

Eigen::Vector2d Distortion::Undistort(const Eigen::Vector2d& observed) const {
  if (IsNone()) return observed;
  if (model == DistortionModel::kRadialCorrective) return RadialCorrect(*this, observed);
  return InvertMap([this](const Eigen::Vector2d& i) { return OpenCVDistort(*this, i); }, observed);
}

Camera::Camera(const Intrinsics& intrinsics, const Distortion& distortion,
               const Eigen::Matrix3d& camera_from_world, const Eigen::Vector3d& center_world)
    : intrinsics_(intrinsics),
      distortion_(distortion),
      camera_from_world_(camera_from_world),
      center_world_(center_world) {
  intrinsics_.Check();
}

Eigen::Matrix<double, 3, 4> Camera::ProjectionMatrix() const {
  Eigen::Matrix<double, 3, 4> i_minus_t;
  i_minus_t << Eigen::Matrix3d::Identity(), -center_world_;
  return intrinsics_.K() * camera_from_world_ * i_minus_t;
}

Eigen::Vector2d Camera::NormalizedToPixel(const Eigen::Vector2d& normalized) const {
  const Eigen::Vector2d d = distortion_.Distort(normalized);
  return {intrinsics_.alpha_u * d.x() + intrinsics_.beta * d.y() + intrinsics_.u0,
          intrinsics_.alpha_v * d.y() + intrinsics_.v0};
}

Eigen::Vector2d Camera::PixelToNormalized(const Eigen::Vector2d& pixel) const {
  // Eq. (2-7): inverse of the intrinsic matrix.
  const double y = (pixel.y() - intrinsics_.v0) / intrinsics_.alpha_v;
  const double x = (pixel.x() - intrinsics_.u0 - intrinsics_.beta * y) / intrinsics_.alpha_u;
  return distortion_.Undistort(Eigen::Vector2d(x, y));
}

std::optional<Eigen::Vector2d> Camera::Project(const Eigen::Vector3d& point_world) const {
  const Eigen::Vector3d pc = camera_from_world_ * (point_world - center_world_);
  if (pc.z() <= 0.0) return std::nullopt;
  return NormalizedToPixel(Eigen::Vector2d(pc.x() / pc.z(), pc.y() / pc.z()));
}

Eigen::Vector3d Camera::Unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d n = PixelToNormalized(pixel);
  return (camera_from_world_.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

ProjectionParts DecomposeProjection(const Eigen::Matrix<double, 3, 4>& p_in,
                                    double rotation_determinant) {
  LOOKOUT_CHECK(p_in.allFinite()) << "projection matrix holds NaN or infinity";
  const double scale = p_in.block<1, 3>(2, 0).norm();
  LOOKOUT_CHECK(scale > 0.0) << "projection matrix has a zero third row";
  // Eq. (2-23): scale so that |p3| = 1.
  Eigen::Matrix<double, 3, 4> p = p_in / scale;
  const Eigen::Vector3d p1 = p.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d p2 = p.block<1, 3>(1, 0).transpose();
  const Eigen::Vector3d p3 = p.block<1, 3>(2, 0).transpose();
  ProjectionParts parts;
  Intrinsics& in = parts.intrinsics;
  in.u0 = p1.dot(p3);                                   // Eq. (2-24)
  in.v0 = p2.dot(p3);                                   // Eq. (2-25)
  in.alpha_v = p2.cross(p3).norm();                     // Eq. (2-26)
  in.beta = (p1.dot(p2) - in.u0 * in.v0) / in.alpha_v;  // Eq. (2-27)
  const double a = p1.cross(p3).norm();
  in.alpha_u = std::sqrt(std::max(0.0, a * a - in.beta * in.beta));  // Eq. (2-28), exact form
  // Eq. (2-29), (2-30): [R | -R T] = K^-1 P.
  Eigen::Matrix<double, 3, 4> rt = in.K().inverse() * p;
  if (rt.block<3, 3>(0, 0).determinant() * rotation_determinant < 0.0) rt = -rt;
  parts.camera_from_world = rt.block<3, 3>(0, 0);
  parts.center_world = -parts.camera_from_world.inverse() * rt.col(3);
  return parts;
}

}  // namespace lookout
