#include "core/geometry/triangulation.h"

#include <Eigen/Dense>

namespace lookout {

Eigen::Vector3d TriangulateLinear(const Matrix34d& p, const Eigen::Vector2d& uv_r,
                                  const Matrix34d& q, const Eigen::Vector2d& uv_l) {
  Eigen::Matrix<double, 4, 3> a;
  Eigen::Vector4d b;
  const auto rows = [&](const Matrix34d& m, const Eigen::Vector2d& uv, int at) {
    for (int k = 0; k < 2; ++k) {
      // Eq. (2-21): (m3 uv_k - m_k) . X = m_k4 - m34 uv_k
      a.row(at + k) = m.block<1, 3>(2, 0) * uv[k] - m.block<1, 3>(k, 0);
      b[at + k] = m(k, 3) - m(2, 3) * uv[k];
    }
  };
  rows(p, uv_r, 0);
  rows(q, uv_l, 2);
  return a.colPivHouseholderQr().solve(b);
}

Eigen::Vector2d NormalizePoint(const Eigen::Matrix3d& r, const Eigen::Vector2d& xy) {
  const Eigen::Vector3d h = r * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
  return h.head<2>() / h.z();
}

Eigen::Vector3d TriangulateStandard(const Eigen::Vector2d& n_left, const Eigen::Vector2d& n_right,
                                    double baseline_m) {
  const double scale = baseline_m / (n_left.x() - n_right.x());
  return scale * Eigen::Vector3d(0.5 * (n_left.x() + n_right.x()), n_left.y(), 1.0);
}

}  // namespace lookout
