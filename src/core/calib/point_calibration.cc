#include "core/calib/point_calibration.h"

#include "core/calib/camera_refine.h"
#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

namespace lookout {
namespace {

// The nearest rotation of the camera-handed kind to a decomposed R (noise leaves it slightly
// non-orthonormal), as φ of Eq. (7-2).
Eigen::Vector3d PhiOfDecomposedRotation(const Eigen::Matrix3d& camera_from_ship) {
  const Eigen::Matrix3d m = camera_from_ship * kYFlip;  // RotXYZ(φ), a proper rotation
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1;
    r = u * svd.matrixV().transpose();
  }
  return PhiFromCameraFromShip(r * kYFlip);
}

// Fits, flags points above outlier_px, and fits again without them while enough remain.
template <typename Fit>
CameraCalibration FitWithoutOutliers(const std::vector<SurveyedPoint>& points, double outlier_px,
                                     int min_points, Fit fit) {
  CameraCalibration cal = fit(points);
  if (outlier_px > 0) {
    std::vector<SurveyedPoint> inliers;
    for (size_t i = 0; i < points.size(); ++i) {
      if (cal.residuals[i].error_px <= outlier_px) inliers.push_back(points[i]);
    }
    if (inliers.size() < points.size() && static_cast<int>(inliers.size()) >= min_points) {
      cal = fit(inliers);
    }
  }
  cal.residuals = Reproject(cal.camera, points, outlier_px);
  cal.outliers = 0;
  std::vector<PointResidual> used;
  for (const PointResidual& r : cal.residuals) {
    if (r.outlier)
      ++cal.outliers;
    else
      used.push_back(r);
  }
  cal.rms_px = RmsError(used);
  return cal;
}

RigCamera CameraFromDlt(const DltResult& dlt, const Distortion& distortion,
                        const PointCalibrationOptions& options) {
  RigCamera cam;
  const Intrinsics& k = dlt.parts.intrinsics;
  cam.intrinsics.width_px = options.width_px;
  cam.intrinsics.height_px = options.height_px;
  cam.intrinsics.alpha_u = k.alpha_u;
  cam.intrinsics.alpha_v = k.alpha_v;
  cam.intrinsics.u0 = k.u0;
  cam.intrinsics.v0 = k.v0;
  cam.intrinsics.beta = options.estimate_skew ? k.beta : 0.0;
  cam.distortion = distortion;
  cam.position_ship_m = dlt.parts.center_world;
  cam.phi_deg = PhiOfDecomposedRotation(dlt.parts.camera_from_world);
  return cam;
}

}  // namespace

void PointCalibrationOptions::Check() const {
  LOOKOUT_CHECK(width_px > 0 && height_px > 0)
      << "width_px, height_px: the image size must be given (got " << width_px << "x" << height_px
      << ")";
  LOOKOUT_CHECK(outlier_px >= 0 && std::isfinite(outlier_px)) << "outlier_px must be >= 0";
  LOOKOUT_CHECK(max_refine_iterations >= 0) << "max_refine_iterations must be >= 0";
}

std::vector<PointResidual> Reproject(const RigCamera& camera,
                                     const std::vector<SurveyedPoint>& points, double outlier_px) {
  const Camera cam = camera.InShip();
  std::vector<PointResidual> out;
  for (const SurveyedPoint& p : points) {
    PointResidual r;
    r.name = p.name;
    r.observed_px = p.pixel;
    const std::optional<Eigen::Vector2d> px = cam.Project(p.position_m);
    r.reprojected_px = px.value_or(Eigen::Vector2d::Constant(NAN));
    r.error_px = px ? (*px - p.pixel).norm() : std::numeric_limits<double>::infinity();
    r.outlier = outlier_px > 0 && !(r.error_px <= outlier_px);
    out.push_back(r);
  }
  return out;
}

CameraCalibration CalibrateCameraFromPoints(const std::vector<SurveyedPoint>& points,
                                            const PointCalibrationOptions& options) {
  options.Check();
  CheckPointSet(points, 6, "camera calibration from points");
  const auto fit = [&](const std::vector<SurveyedPoint>& pts) {
    // The dissertation's route (DLT, Eq. 2-37 iteration), and the plain DLT as a second start
    // for the refinement: with noisy points the iteration's fixed point can be far from the
    // least-squares one, and the refinement keeps whichever start ends lower.
    std::vector<RigCamera> starts;
    int iterations = 0;
    if (options.estimate_distortion) {
      const RadialDistortionResult rd = CalibrateWithRadialDistortion(pts, options.radial);
      starts.push_back(CameraFromDlt(rd.dlt, rd.distortion, options));
      iterations = rd.iterations;
    }
    Distortion none;
    none.model =
        options.estimate_distortion ? DistortionModel::kRadialCorrective : DistortionModel::kNone;
    starts.push_back(CameraFromDlt(SolveDlt(pts, options.radial.dlt), none, options));
    CameraCalibration best;
    best.rms_px = std::numeric_limits<double>::infinity();
    for (const RigCamera& start : starts) {
      CameraCalibration cal;
      if (options.refine && options.max_refine_iterations > 0) {
        RefineOptions ro;
        ro.mask.skew = options.estimate_skew;
        ro.mask.radial = options.estimate_distortion;
        ro.max_iterations = options.max_refine_iterations;
        cal = RefineCamera(pts, start, ro);
      } else {
        cal.camera = start;
        cal.residuals = Reproject(start, pts, 0.0);
        cal.rms_px = RmsError(cal.residuals);
      }
      if (cal.rms_px < best.rms_px) best = cal;
      if (!options.refine) break;  // the dissertation's result as it is
    }
    best.method = options.refine                ? "dlt+refined"
                  : options.estimate_distortion ? "dlt+distortion"
                                                : "dlt";
    best.iterations = iterations;
    return best;
  };
  return FitWithoutOutliers(points, options.outlier_px, 6, fit);
}

CameraCalibration CalibratePoseFromPoints(const std::vector<SurveyedPoint>& points,
                                          const Intrinsics& intrinsics,
                                          const Distortion& distortion,
                                          const PoseOptions& options) {
  intrinsics.Check();
  CheckPointSet(points, 4, "camera pose from points");
  const auto fit = [&](const std::vector<SurveyedPoint>& pts) {
    // PnP on ideal normalised coordinates (any lens model), in a frame of the camera's
    // handedness (Y down) so that OpenCV's rotation is proper.
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    const Camera lens(intrinsics, distortion, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    for (const SurveyedPoint& p : pts) {
      const Eigen::Vector3d q = kYFlip * p.position_m;
      object.emplace_back(q.x(), q.y(), q.z());
      const Eigen::Vector2d n = lens.PixelToNormalized(p.pixel);
      image.emplace_back(n.x(), n.y());
    }
    cv::Mat rvec, tvec;
    const bool ok =
        cv::solvePnP(object, image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec, tvec, false,
                     pts.size() >= 6 ? cv::SOLVEPNP_ITERATIVE : cv::SOLVEPNP_SQPNP);
    LOOKOUT_CHECK(ok) << "camera pose from points: PnP found no solution (check the pixel and "
                         "3D columns belong to the same points)";
    cv::Mat rm;
    cv::Rodrigues(rvec, rm);
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i) {
      t(i) = tvec.at<double>(i);
      for (int j = 0; j < 3; ++j) r(i, j) = rm.at<double>(i, j);
    }
    RigCamera cam;
    cam.intrinsics = intrinsics;
    cam.distortion = distortion;
    const Eigen::Matrix3d camera_from_ship = r * kYFlip;
    cam.phi_deg = PhiFromCameraFromShip(camera_from_ship);
    cam.position_ship_m = -camera_from_ship.transpose() * t;
    RefineOptions ro;
    ro.mask.intrinsics = options.refine_intrinsics &&
                         static_cast<int>(pts.size()) >= options.min_points_for_intrinsics;
    ro.max_iterations = options.max_iterations;
    CameraCalibration cal = RefineCamera(pts, cam, ro);
    cal.method = ro.mask.intrinsics ? "pnp+intrinsics" : "pnp";
    return cal;
  };
  return FitWithoutOutliers(points, options.outlier_px, 4, fit);
}

}  // namespace lookout
