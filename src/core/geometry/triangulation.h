#pragma once

#include <Eigen/Core>

namespace lookout {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

// Eq. (2-22): the point seen at uv_right through P (right camera) and at uv_left through Q
// (left camera), by linear least squares on the four equations of Eq. (2-21). Works for any
// pair of projection matrices (no rectification needed).
Eigen::Vector3d TriangulateLinear(const Matrix34d& p_right, const Eigen::Vector2d& uv_right,
                                  const Matrix34d& q_left, const Eigen::Vector2d& uv_left);

// Eq. (3-3), (3-4): a normalised image point (x, y) of a camera turned by R into the standard
// configuration, R being rect_from_camera.
Eigen::Vector2d NormalizePoint(const Eigen::Matrix3d& rect_from_camera, const Eigen::Vector2d& xy);

// Eq. (3-5): the point in the standard configuration (cameras at -B/2 and +B/2 on x, unit focal
// length) from normalised left and right coordinates; origin midway between the cameras.
// The caller checks that nx_left > nx_right (a positive disparity).
Eigen::Vector3d TriangulateStandard(const Eigen::Vector2d& n_left, const Eigen::Vector2d& n_right,
                                    double baseline_m);

}  // namespace lookout
