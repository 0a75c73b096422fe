#include "core/calib/dlt.h"

#include "core/util/check.h"

#include <cmath>

#include <Eigen/Dense>

namespace lookout {
namespace {

// Hartley's conditioning: move the centroid to the origin and scale the mean distance to √d.
template <int D>
Eigen::Matrix<double, D + 1, D + 1> Conditioner(const std::vector<Eigen::Matrix<double, D, 1>>& x) {
  Eigen::Matrix<double, D, 1> mean = Eigen::Matrix<double, D, 1>::Zero();
  for (const auto& p : x) mean += p;
  mean /= x.size();
  double dist = 0.0;
  for (const auto& p : x) dist += (p - mean).norm();
  dist /= x.size();
  const double s = std::sqrt(static_cast<double>(D)) / std::max(dist, 1e-12);
  Eigen::Matrix<double, D + 1, D + 1> t = Eigen::Matrix<double, D + 1, D + 1>::Identity();
  t.template topLeftCorner<D, D>() *= s;
  t.template topRightCorner<D, 1>() = -s * mean;
  return t;
}

// Eq. (2-15), (2-16) as the homogeneous rows of A p = 0 (12 unknowns, up to scale).
Eigen::Matrix<double, 3, 4> SolveHomogeneous(const std::vector<Eigen::Vector3d>& X,
                                             const std::vector<Eigen::Vector2d>& x,
                                             double* condition) {
  const int n = static_cast<int>(X.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 12);
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVector4d h(X[i].x(), X[i].y(), X[i].z(), 1.0);
    a.block<1, 4>(2 * i, 0) = h;
    a.block<1, 4>(2 * i, 8) = -x[i].x() * h;
    a.block<1, 4>(2 * i + 1, 4) = h;
    a.block<1, 4>(2 * i + 1, 8) = -x[i].y() * h;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  *condition = s(0) / std::max(s(10), 1e-300);
  const Eigen::VectorXd p = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> m;
  m << p.segment<4>(0).transpose(), p.segment<4>(4).transpose(), p.segment<4>(8).transpose();
  return m;
}

// Eq. (2-17) as printed: p34 = 1 and 11 unknowns by linear least squares.
Eigen::Matrix<double, 3, 4> SolveAsPrinted(const std::vector<Eigen::Vector3d>& X,
                                           const std::vector<Eigen::Vector2d>& x,
                                           double* condition) {
  const int n = static_cast<int>(X.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 11);
  Eigen::VectorXd b(2 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVector3d p = X[i].transpose();
    a.block<1, 3>(2 * i, 0) = p;
    a(2 * i, 3) = 1.0;
    a.block<1, 3>(2 * i, 8) = -x[i].x() * p;
    a.block<1, 3>(2 * i + 1, 4) = p;
    a(2 * i + 1, 7) = 1.0;
    a.block<1, 3>(2 * i + 1, 8) = -x[i].y() * p;
    b(2 * i) = x[i].x();
    b(2 * i + 1) = x[i].y();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  *condition = svd.singularValues()(0) / std::max(svd.singularValues()(10), 1e-300);
  const Eigen::VectorXd p = svd.solve(b);
  Eigen::Matrix<double, 3, 4> m;
  m << p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7), p(8), p(9), p(10), 1.0;
  return m;
}

}  // namespace

DltResult SolveDlt(const std::vector<SurveyedPoint>& points, const DltOptions& options,
                   double rotation_determinant) {
  CheckPointSet(points, 6, "DLT");
  std::vector<Eigen::Vector3d> X;
  std::vector<Eigen::Vector2d> x;
  for (const SurveyedPoint& p : points) {
    X.push_back(p.position_m);
    x.push_back(p.pixel);
  }
  DltResult result;
  Eigen::Matrix<double, 3, 4> p;
  if (options.normalize) {
    const Eigen::Matrix3d t2 = Conditioner<2>(x);
    const Eigen::Matrix4d t3 = Conditioner<3>(X);
    std::vector<Eigen::Vector3d> Xn;
    std::vector<Eigen::Vector2d> xn;
    for (size_t i = 0; i < X.size(); ++i) {
      Xn.push_back((t3 * X[i].homogeneous()).hnormalized());
      xn.push_back((t2 * x[i].homogeneous()).hnormalized());
    }
    p = t2.inverse() * SolveHomogeneous(Xn, xn, &result.condition) * t3;
  } else {
    p = SolveAsPrinted(X, x, &result.condition);
  }
  LOOKOUT_CHECK(p.allFinite()) << "DLT: the solution is not finite (degenerate points)";
  // Positive depth for the points: the sign that puts their mean in front of the camera.
  double depth = 0.0;
  for (const Eigen::Vector3d& q : X) depth += p.row(2).dot(q.homogeneous());
  if (depth < 0) p = -p;
  result.projection = p / p(2, 3);  // p34 = 1 (Eq. 2-14) when it is not ~0
  if (!result.projection.allFinite() || std::abs(p(2, 3)) < 1e-12 * p.norm()) {
    result.projection = p / p.block<1, 3>(2, 0).norm();
  }
  result.parts = DecomposeProjection(result.projection, rotation_determinant);
  for (size_t i = 0; i < points.size(); ++i) {
    PointResidual r;
    r.name = points[i].name;
    r.observed_px = x[i];
    r.reprojected_px = (result.projection * X[i].homogeneous()).hnormalized();
    r.error_px = (r.reprojected_px - r.observed_px).norm();
    result.residuals.push_back(r);
  }
  result.rms_px = RmsError(result.residuals);
  return result;
}

}  // namespace lookout
