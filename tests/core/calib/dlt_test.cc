// DLT (Eq. 2-15 to 2-17) and its decomposition (Eq. 2-23 to 2-30) against a known camera.
#include "core/calib/dlt.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include "calib_test_support.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using testing::CalibrationTruthRig;
using testing::HarbourLandmarks;

TEST(SolveDlt, RecoversKRTExactlyFromNoiseFreePoints) {
  const StereoRig truth = CalibrationTruthRig();
  for (bool normalize : {true, false}) {
    const std::vector<SurveyedPoint> points = HarbourLandmarks(truth.left, 30, 0.0, 7);
    DltOptions options;
    options.normalize = normalize;
    const DltResult dlt = SolveDlt(points, options);
    const Intrinsics& k = dlt.parts.intrinsics;
    const Intrinsics& t = truth.left.intrinsics;
    // Unconditioned, the system of Eq. (2-17) mixes pixels with metres up to 1.5 km: expect
    // far less precision than with Hartley's normalisation.
    const double tol = normalize ? 1e-6 : 1e-3;
    EXPECT_NEAR(k.alpha_u, t.alpha_u, tol * t.alpha_u) << "normalize " << normalize;
    EXPECT_NEAR(k.alpha_v, t.alpha_v, tol * t.alpha_v);
    EXPECT_NEAR(k.u0, t.u0, tol * 1000);
    EXPECT_NEAR(k.v0, t.v0, tol * 1000);
    EXPECT_NEAR(k.beta, 0.0, tol * 1000);
    EXPECT_LT((dlt.parts.center_world - truth.left.position_ship_m).norm(), tol * 100);
    EXPECT_LT((dlt.parts.camera_from_world - truth.left.CameraFromShip()).norm(), tol);
    EXPECT_LT(dlt.rms_px, tol);
    if (normalize) {
      EXPECT_LT(dlt.condition, 1e4) << "Hartley's normalisation keeps the system conditioned";
    }
  }
}

TEST(SolveDlt, ConditioningMattersWithNoise) {
  // Eq. (2-17) as printed against the normalised system, same 0.3 px noise: the normalised one
  // must be no worse (Hartley 1997). The DLT minimises an algebraic error that weights each
  // point by its depth (30 m to 1.5 km here), so its RMS stays above the noise's √2·0.3 px;
  // the refinement (point_calibration) brings it down.
  const StereoRig truth = CalibrationTruthRig();
  const std::vector<SurveyedPoint> points = HarbourLandmarks(truth.left, 40, 0.3, 11);
  DltOptions raw;
  raw.normalize = false;
  const DltResult a = SolveDlt(points);
  const DltResult b = SolveDlt(points, raw);
  std::cout << "DLT RMS normalised " << a.rms_px << " px (condition " << a.condition
            << "), as printed " << b.rms_px << " px (condition " << b.condition << ")\n";
  EXPECT_LE(a.rms_px, b.rms_px + 1e-9);
  EXPECT_LT(a.rms_px, 1.5 * std::sqrt(2.0) * 0.3);
  EXPECT_GT(a.condition * 1e3, 1.0);
  EXPECT_GT(b.condition, 100 * a.condition);
}

TEST(SolveDlt, RejectsDegeneratePointSets) {
  const StereoRig truth = CalibrationTruthRig();
  std::vector<SurveyedPoint> points = HarbourLandmarks(truth.left, 12, 0.0, 3);
  const auto message = [](const std::vector<SurveyedPoint>& p) {
    try {
      SolveDlt(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({points.begin(), points.begin() + 5}).find("5 points, at least 6"),
            std::string::npos);
  std::vector<SurveyedPoint> coplanar = points;
  for (SurveyedPoint& p : coplanar) {
    p.position_m.y() = 3.0;  // all on one horizontal plane
    p.pixel = *truth.left.InShip().Project(p.position_m);
  }
  EXPECT_NE(message(coplanar).find("the points lie in one plane: add points off it"),
            std::string::npos)
      << message(coplanar);
  std::vector<SurveyedPoint> duplicate = points;
  duplicate[4].position_m = duplicate[2].position_m;
  EXPECT_NE(message(duplicate).find("'L3' and 'L5' have the same 3D position"), std::string::npos)
      << message(duplicate);
  std::vector<SurveyedPoint> nan = points;
  nan[6].pixel.x() = std::nan("");
  EXPECT_NE(message(nan).find("point 'L7' has a NaN"), std::string::npos) << message(nan);
  std::vector<SurveyedPoint> line = points;
  for (size_t i = 0; i < line.size(); ++i)
    line[i].position_m = Eigen::Vector3d(1.0 * i, 2.0 * i, 50.0 + i);
  EXPECT_NE(message(line).find("one line"), std::string::npos) << message(line);
}

}  // namespace
}  // namespace lookout
