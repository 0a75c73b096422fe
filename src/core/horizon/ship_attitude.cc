#include "core/horizon/ship_attitude.h"

#include "core/geometry/earth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace lookout {
namespace {

// How far a pixel's ray lies below the horizon of its camera, in pixels of elevation: the
// angle between the ray and the cone of rays grazing the sea, times α_v. Zero on the line.
double BelowHorizonPx(const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d to_center = EarthCenterWorld() - camera.center_world();
  const double grazing = std::asin(kEarthRadiusM / to_center.norm());
  const double cos_angle = camera.Unproject(pixel).dot(to_center.normalized());
  return (grazing - std::acos(std::clamp(cos_angle, -1.0, 1.0))) * camera.intrinsics().alpha_v;
}

// Points of a detected line to fit: its edge points when the detector gave them, else points
// of the straight line across the image. Each camera weighs as its line's confidence.
struct LinePoint {
  int side;
  Eigen::Vector2d pixel;
  double weight;
};

constexpr double kLineShares[] = {0.1, 0.3, 0.5, 0.7, 0.9};

void AddLinePoints(const StereoRig& rig, Side side, const SeaSkyLine& line,
                   std::vector<LinePoint>* out) {
  if (!line.found) return;
  std::vector<Eigen::Vector2d> pixels = line.support;
  if (pixels.empty()) {
    const Intrinsics& k = rig.camera(side).intrinsics;
    const double slope = -std::tan(DegToRad(line.theta_deg));
    for (double share : kLineShares) {
      const double u = share * (k.width_px - 1);
      pixels.emplace_back(u, line.v_px + slope * (u - k.u0));
    }
  }
  const double weight = std::max(1e-3, line.confidence) / pixels.size();
  for (const Eigen::Vector2d& p : pixels) out->push_back({static_cast<int>(side), p, weight});
}

// Each point's distance below the model's sea-sky line, in pixels, weighted.
Eigen::VectorXd Residuals(const StereoRig& rig, const std::vector<LinePoint>& points,
                          const Eigen::Vector2d& roll_pitch_deg) {
  const Attitude attitude{roll_pitch_deg.x(), roll_pitch_deg.y()};
  const Camera cameras[2] = {rig.left.InWorld(attitude), rig.right.InWorld(attitude)};
  Eigen::VectorXd r(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    r[i] = std::sqrt(points[i].weight) * BelowHorizonPx(cameras[points[i].side], points[i].pixel);
  }
  return r;
}

}  // namespace

Attitude AttitudeFromLineClosedForm(const RigCamera& camera, double height_m,
                                    const SeaSkyLine& line) {
  const Intrinsics& k = camera.intrinsics;
  // Eq. (7-3) as printed measures θH clockwise (v grows downwards); ours is counter-clockwise.
  const double tan_h = std::tan(-DegToRad(line.theta_deg));
  const double denominator = k.alpha_v - k.beta * tan_h;
  // Eq. (7-13): roll; the printed signs are for the dissertation's Y-down ship frame, in which
  // a starboard-down roll turns the horizon clockwise; ours turns it counter-clockwise.
  const double roll = std::atan(k.alpha_u * tan_h / denominator) + DegToRad(camera.phi_deg.z());
  // Eq. (7-14): pitch, with the dip: a level camera already sees the horizon below its centre.
  const double pitch = std::atan((line.v_px - k.v0) / denominator) - HorizonDipRad(height_m) -
                       DegToRad(camera.phi_deg.x());
  return Attitude{-RadToDeg(roll), RadToDeg(pitch)};
}

AttitudeEstimate EstimateAttitude(const StereoRig& rig, const SeaSkyLine& left,
                                  const SeaSkyLine& right) {
  AttitudeEstimate estimate;
  std::vector<LinePoint> points;
  AddLinePoints(rig, Side::kLeft, left, &points);
  AddLinePoints(rig, Side::kRight, right, &points);
  estimate.cameras_used = (left.found ? 1 : 0) + (right.found ? 1 : 0);
  if (estimate.cameras_used == 0) return estimate;

  // Start from the closed form of the camera that saw the line (both: their mean).
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const SeaSkyLine& line = side == Side::kLeft ? left : right;
    if (!line.found) continue;
    const Attitude a = AttitudeFromLineClosedForm(rig.camera(side), rig.HeightM(), line);
    x += Eigen::Vector2d(a.roll_deg, a.pitch_deg) / estimate.cameras_used;
  }
  // Gauss-Newton on the exact model: sphere, distortion and each camera's φ and position.
  constexpr double kStepDeg = 1e-4;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::VectorXd r = Residuals(rig, points, x);
    Eigen::MatrixXd jacobian(r.size(), 2);
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d step = x;
      step[j] += kStepDeg;
      jacobian.col(j) = (Residuals(rig, points, step) - r) / kStepDeg;
    }
    const Eigen::Vector2d delta =
        (jacobian.transpose() * jacobian).ldlt().solve(-jacobian.transpose() * r);
    if (!delta.allFinite()) return estimate;
    x += delta;
    if (delta.norm() < 1e-7) break;
  }
  const Eigen::VectorXd r = Residuals(rig, points, x);
  double weight_sum = 0.0;
  for (const LinePoint& p : points) weight_sum += p.weight;
  estimate.residual_px = std::sqrt(r.squaredNorm() / weight_sum);
  estimate.attitude = Attitude{x.x(), x.y()};
  estimate.valid = x.allFinite() && std::abs(x.x()) < 45.0 && std::abs(x.y()) < 30.0;
  return estimate;
}

}  // namespace lookout
