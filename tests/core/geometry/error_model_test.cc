#include "core/geometry/error_model.h"

#include "core/geometry/rotation.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The dissertation's rig (ch. 4.2, Fig. 7-2): 8.14 m baseline, 43° view, 720 px, δ = 0.1 px.
StereoErrorModel DissertationRig() {
  StereoErrorModel model;
  model.baseline_m = 8.14;
  model.hfov_deg = 43.0;
  model.width_px = 720;
  model.match_error_px = 0.1;
  return model;
}

TEST(OrientationDepthErrorRatio, AlphaOfTheDissertationsExample) {
  // Ch. 4.1: L_B = 20 m, D = 2000 m. Eq. (4-1) D = (L_B/2) tan α gives
  // α = atan(2D/L_B) = atan(200) = 90° - atan(1/200) = 90° - 0.28648° = 89.71352°.
  EXPECT_NEAR(RadToDeg(std::atan(2.0 * 2000.0 / 20.0)), 89.7135, 5e-5);
}

TEST(OrientationDepthErrorRatio, QuotedFigureAt2000mWith20mBaseline) {
  // Ch. 4.1: "0.2° of orientation error result in 4626m of depth error when the object is at
  // 2000m distance and baseline is 20m". Eq. (4-3) with k = 2000/20 = 100:
  //   tan 0.2° = 0.00349067268
  //   numerator   (1 + 4·100²) · 0.00349067268 = 40001 · 0.00349067268 = 139.6303979
  //   denominator 2·100 · (1 - 200 · 0.00349067268) = 200 · 0.3018654637 = 60.37309274
  //   ΔD/D = 2.312791868, ΔD = 4625.58 m. Agrees with the text (4626 m, rounded).
  const double ratio = OrientationDepthErrorRatio(100.0, DegToRad(0.2));
  EXPECT_NEAR(ratio, 2.312791868, 1e-8);
  EXPECT_NEAR(ratio * 2000.0, 4625.58, 0.01);
  EXPECT_EQ(std::lround(ratio * 2000.0), 4626);
}

TEST(OrientationDepthErrorRatio, QuotedFigureAt1000mWith8_14mBaseline) {
  // Ch. 4.1: "the 3D error is 6025 meters when the baseline is 8,14 meters and object distance
  // is 1000 meters" (Δα = 0.2° as above). k = 1000/8.14 = 122.8501229:
  //   numerator   (1 + 4k²) tan 0.2° = 60369.61074 · 0.00349067268 = 210.7305510
  //   denominator 2k (1 - 2k tan 0.2°) = 245.7002457 · (1 - 0.8576591355) = 34.97318537
  //   ΔD/D = 6.025489207, ΔD = 6025.49 m. Agrees with the text (6025 m).
  const double ratio = OrientationDepthErrorRatio(1000.0 / 8.14, DegToRad(0.2));
  EXPECT_NEAR(ratio, 6.025489207, 1e-8);
  EXPECT_NEAR(ratio * 1000.0, 6025.49, 0.01);
  EXPECT_EQ(std::lround(ratio * 1000.0), 6025);
}

TEST(OrientationDepthErrorRatio, UnboundedWhenTheRaysNoLongerMeet) {
  // The denominator 2k (1 - 2k tan Δα) vanishes at tan Δα = 1/(2k); for k = 100 that is
  // atan(1/200) = 0.2864765°.
  EXPECT_TRUE(std::isfinite(OrientationDepthErrorRatio(100.0, DegToRad(0.2864))));
  EXPECT_EQ(OrientationDepthErrorRatio(100.0, std::atan(1.0 / 200.0) + 1e-12), kInf);
  EXPECT_EQ(OrientationDepthErrorRatio(100.0, DegToRad(0.3)), kInf);
  EXPECT_EQ(OrientationDepthErrorRatio(100.0, DegToRad(5.0)), kInf);
  // An error the other way shortens the range and stays bounded: k = 100, Δα = -0.2°:
  //   40001 · (-0.00349067268) / (200 · (1 + 0.6981345363)) = -139.6303979 / 339.6269073
  //   = -0.4111284.
  EXPECT_NEAR(OrientationDepthErrorRatio(100.0, DegToRad(-0.2)), -0.4111284, 1e-6);
  EXPECT_EQ(OrientationDepthErrorRatio(100.0, 0.0), 0.0);
}

TEST(OrientationDepthErrorRatio, AgreesWithEq4_1And4_2) {
  // Eq. (4-3) is (4-2) over (4-1) minus one: check it against tan directly.
  for (double k : {5.0, 50.0, 122.85}) {
    for (double delta_deg : {-0.5, -0.01, 0.001, 0.05}) {
      const double alpha = std::atan(2.0 * k);
      const double expected = std::tan(alpha + DegToRad(delta_deg)) / std::tan(alpha) - 1.0;
      EXPECT_NEAR(OrientationDepthErrorRatio(k, DegToRad(delta_deg)), expected,
                  1e-9 * std::max(1.0, std::abs(expected)))
          << "k " << k << " delta " << delta_deg;
    }
  }
}

TEST(MatchingErrorNormalized, DissertationNumbers) {
  // Eq. (4-8) with ch. 4.4's numbers N = 720, δ = 0.1, θ = 45°:
  //   2 · 0.1 / 720 = 2.777778e-4; tan 22.5° = 0.4142136; ε = 1.150593e-4 (the 1.1e-4 of 4-12).
  EXPECT_NEAR(MatchingErrorNormalized(0.1, 720, 45.0), 1.1506e-4, 1e-8);
  EXPECT_NEAR(MatchingErrorNormalized(0.1, 720, 45.0), 1.150593229e-4, 1e-13);
  // The rig itself has θ = 43°: tan 21.5° = 0.3939105, ε = 2.777778e-4 · 0.3939105 = 1.094196e-4.
  EXPECT_NEAR(MatchingErrorNormalized(0.1, 720, 43.0), 1.094195766e-4, 1e-13);
  // A modern rig, 1920 px over 20°: 2 · 0.1 / 1920 · tan 10° = 1.041667e-4 · 0.1763270
  //   = 1.836739e-5.
  EXPECT_NEAR(MatchingErrorNormalized(0.1, 1920, 20.0), 1.836739382e-5, 1e-14);
  // Linear in δ, signed.
  EXPECT_NEAR(MatchingErrorNormalized(-0.5, 720, 45.0), -5.0 * 1.150593229e-4, 1e-13);
}

TEST(ApproxRelativeRangeError, DissertationCoefficient) {
  // Eq. (4-12): ΔZ/Z ≈ 1.1e-4 · Z/L_B; at Z = 1000 m, L_B = 8.14 m:
  //   1.150593e-4 · 1000 / 8.14 = 0.01413505.
  const double epsilon = MatchingErrorNormalized(0.1, 720, 45.0);
  EXPECT_NEAR(ApproxRelativeRangeError(1000.0, 8.14, epsilon), 0.01413505, 1e-8);
  EXPECT_NEAR(ApproxRelativeRangeError(1000.0, 8.14, 1.1e-4), 1.1e-4 * 1000.0 / 8.14, 1e-15);
}

TEST(ApproxRelativeRangeError, CloseToEq4_7WhileBaselineDominates) {
  // The approximation drops εZ against L_B: relative to Eq. (4-7) it is low by a factor
  // (1 - εZ/L_B). The text's "L_B is much larger than εZ when Z is less than 10,000 m" is a
  // stretch: at 10 km, εZ/L_B = 1.1506e-4 · 10000 / 8.14 = 0.141 (14 % low).
  const double epsilon = MatchingErrorNormalized(0.1, 720, 45.0);
  for (double z : {100.0, 1000.0, 5000.0, 10000.0}) {
    const double exact =
        TriangulationErrorFromMatching(Eigen::Vector3d(0.0, 0.0, z), 8.14, epsilon).error_m.z() / z;
    const double approx = ApproxRelativeRangeError(z, 8.14, epsilon);
    EXPECT_NEAR(approx / exact, 1.0 - epsilon * z / 8.14, 1e-12) << z;
  }
}

TEST(TriangulationErrorFromMatching, HandComputed) {
  // P = (30, -5, 1500), L_B = 8.14, ε = 1e-4: εZ = 0.15, factor 0.15 / (8.14 - 0.15) = 0.15 / 7.99
  //   = 0.0187734668; [L_B/2 + X, Y, Z] = [34.07, -5, 1500]
  //   → [0.6396120, -0.0938673, 28.1602003].
  const StereoPointError e =
      TriangulationErrorFromMatching(Eigen::Vector3d(30.0, -5.0, 1500.0), 8.14, 1e-4);
  EXPECT_TRUE(e.bounded);
  EXPECT_NEAR(e.error_m.x(), 0.6396120150, 1e-9);
  EXPECT_NEAR(e.error_m.y(), -0.0938673342, 1e-9);
  EXPECT_NEAR(e.error_m.z(), 28.1602002503, 1e-9);
}

// Projects P into the ideal cameras of Fig. 4-5 (focal length 1 at ±L_B/2), moves x_r by ε and
// triangulates with Eq. (4-4).
Eigen::Vector3d RetriangulateWithShiftedRight(const Eigen::Vector3d& p, double baseline_m,
                                              double epsilon) {
  const double x_l = (p.x() + 0.5 * baseline_m) / p.z();
  const double x_r = (p.x() - 0.5 * baseline_m) / p.z() + epsilon;
  const double y_r = p.y() / p.z();
  const double z = baseline_m / (x_l - x_r);  // Eq. (4-4)
  return Eigen::Vector3d(z * (x_l + x_r) / 2.0, z * y_r, z);
}

TEST(TriangulationErrorFromMatching, MatchesExactRetriangulation) {
  int checked = 0;
  for (double baseline_m : {8.14, 20.0}) {
    for (double epsilon : {-3e-4, -1.15e-4, -1e-6, 1e-6, 1.15e-4, 3e-4}) {
      for (const Eigen::Vector3d& p :
           {Eigen::Vector3d(0.0, 0.0, 1000.0), Eigen::Vector3d(-108.694, 193.502, 917.499),
            Eigen::Vector3d(350.0, -20.0, 2500.0), Eigen::Vector3d(-4.07, 3.0, 60.0),
            Eigen::Vector3d(1200.0, 15.0, 5000.0)}) {
        const StereoPointError e = TriangulationErrorFromMatching(p, baseline_m, epsilon);
        if (baseline_m <= epsilon * p.z()) {
          EXPECT_FALSE(e.bounded);
          continue;
        }
        ASSERT_TRUE(e.bounded);
        const Eigen::Vector3d expected = RetriangulateWithShiftedRight(p, baseline_m, epsilon) - p;
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(e.error_m[i], expected[i], 1e-9)
              << "axis " << i << " P " << p.transpose() << " L_B " << baseline_m << " eps "
              << epsilon;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(TriangulationErrorFromMatching, ErrorLiesAlongTheLeftRay) {
  // Only x_r moves, so P' stays on the left camera's ray through P.
  const Eigen::Vector3d p(250.0, -12.0, 1800.0);
  const Eigen::Vector3d left_ray = p - Eigen::Vector3d(-4.07, 0.0, 0.0);
  const StereoPointError e = TriangulationErrorFromMatching(p, 8.14, 2e-4);
  EXPECT_LT(e.error_m.normalized().cross(left_ray.normalized()).norm(), 1e-12);
}

TEST(TriangulationErrorFromMatching, UnboundedWhenEpsilonZReachesTheBaseline) {
  // L_B = 8.14, ε = 1e-3: εZ = L_B at Z = 8140 m. There the perturbed disparity
  // x_l - (x_r + ε) = L_B/Z - ε is zero: the point is at infinity.
  const StereoPointError at =
      TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, 8140), 8.14, 1e-3);
  EXPECT_FALSE(at.bounded);
  EXPECT_EQ(at.error_m.x(), kInf);  // L_B/2 + X = 4.07 > 0
  EXPECT_EQ(at.error_m.y(), 0.0);   // Y = 0: P' stays on the ray
  EXPECT_EQ(at.error_m.z(), kInf);
  const StereoPointError beyond =
      TriangulationErrorFromMatching(Eigen::Vector3d(-100, 5, 12000), 8.14, 1e-3);
  EXPECT_FALSE(beyond.bounded);
  EXPECT_EQ(beyond.error_m.x(), -kInf);  // L_B/2 + X = -95.93
  EXPECT_EQ(beyond.error_m.y(), kInf);
  EXPECT_TRUE(TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, 8139), 8.14, 1e-3).bounded);
  // The other sign of ε never reaches infinity.
  EXPECT_TRUE(TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, 1e6), 8.14, -1e-3).bounded);
}

TEST(TriangulationErrorFromMatching, RejectsPointsBehindTheRig) {
  EXPECT_THROW(TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, 0), 8.14, 1e-4), Error);
  EXPECT_THROW(TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, -5), 8.14, 1e-4), Error);
  EXPECT_THROW(TriangulationErrorFromMatching(Eigen::Vector3d(0, 0, 50), 0.0, 1e-4), Error);
}

TEST(StereoErrorModel, DissertationRigHandComputed) {
  // ε = 1.094195766e-4 (see MatchingErrorNormalized above).
  // 1000 m: εZ = 0.1094195766, L_B - εZ = 8.0305804234,
  //   ΔZ = 109.4195766 / 8.0305804234 = 13.62536 m (1.362536 %).
  // 2000 m: εZ = 0.2188391531, L_B - εZ = 7.9211608469,
  //   ΔZ = 437.6783063 / 7.9211608469 = 55.25431 m (2.762716 %).
  // -δ at 1000 m: -109.4195766 / (8.14 + 0.1094195766) = -13.26391 m.
  const StereoErrorModel model = DissertationRig();
  EXPECT_NEAR(model.Epsilon(), 1.094195766e-4, 1e-13);
  EXPECT_NEAR(model.RangeErrorM(1000.0), 13.62536, 1e-5);
  EXPECT_NEAR(model.RangeErrorPercent(1000.0), 1.362536, 1e-6);
  EXPECT_NEAR(model.RangeErrorM(2000.0), 55.25431, 1e-5);
  EXPECT_NEAR(model.RangeErrorPercent(2000.0), 2.762716, 1e-6);
  EXPECT_NEAR(model.RangeErrorMinusDeltaM(1000.0), -13.26391, 1e-5);
  // The +δ side is the larger one everywhere.
  for (double z : {10.0, 500.0, 3000.0, 20000.0}) {
    EXPECT_GT(model.RangeErrorM(z), -model.RangeErrorMinusDeltaM(z)) << z;
  }
  // 1 %: Z = 0.01 · 8.14 / (1.094195766e-4 · 1.01) = 0.0814 / 1.105137724e-4 = 736.560 m.
  // 5 %: Z = 0.05 · 8.14 / (1.094195766e-4 · 1.05) = 0.407 / 1.148905554e-4 = 3542.50 m.
  EXPECT_NEAR(model.RangeAtPercent(1.0), 736.560, 1e-3);
  EXPECT_NEAR(model.RangeAtPercent(5.0), 3542.50, 1e-2);
  // Unbounded beyond L_B / ε = 8.14 / 1.094195766e-4 = 74392.54 m.
  EXPECT_NEAR(model.UnboundedBeyondM(), 74392.54, 0.01);
  EXPECT_TRUE(std::isfinite(model.RangeErrorM(74000.0)));
  EXPECT_EQ(model.RangeErrorM(75000.0), kInf);
  EXPECT_EQ(model.RangeErrorPercent(75000.0), kInf);
}

TEST(StereoErrorModel, RangeAtPercentInvertsRangeErrorPercent) {
  StereoErrorModel modern;
  modern.baseline_m = 20.0;
  modern.hfov_deg = 20.0;
  modern.width_px = 1920;
  modern.match_error_px = 0.1;
  for (const StereoErrorModel& model : {DissertationRig(), modern}) {
    for (double percent : {0.01, 0.5, 1.0, 5.0, 20.0, 100.0, 1000.0}) {
      const double range_m = model.RangeAtPercent(percent);
      EXPECT_NEAR(model.RangeErrorPercent(range_m), percent, 1e-9 * percent) << percent;
      EXPECT_LT(range_m, model.UnboundedBeyondM());
    }
  }
}

TEST(StereoErrorModel, DissertationsFiveKilometreClaim) {
  // Ch. 4.4 after Eq. (4-12): "if the baseline length L_B can be set to be 20 meters, we can
  // measure an object up to 5km with an error less than one per cent" (N = 720, δ = 0.1,
  // θ = 45°). Eq. (4-12) gives 1.1506e-4 · 5000 / 20 = 0.0288 (2.9 %), and Eq. (4-7)
  // 0.5753 / (20 - 0.5753) = 0.0296 (3.0 %): the claim does NOT follow from these numbers.
  // 1 % is reached at 0.01 · 20 / (1.1506e-4 · 1.01) = 1721 m; 5 km would need δ ≈ 0.034 px.
  StereoErrorModel model;
  model.baseline_m = 20.0;
  model.hfov_deg = 45.0;
  model.width_px = 720;
  model.match_error_px = 0.1;
  EXPECT_NEAR(ApproxRelativeRangeError(5000.0, 20.0, model.Epsilon()), 0.02876, 1e-5);
  EXPECT_NEAR(model.RangeErrorPercent(5000.0), 2.9617, 1e-4);
  EXPECT_NEAR(model.RangeAtPercent(1.0), 1721.0, 0.1);
}

TEST(StereoErrorModel, CheckNamesTheBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*spoil)(StereoErrorModel&, double);
  };
  const Case cases[] = {
      {"baseline_m", [](StereoErrorModel& m, double v) { m.baseline_m = v; }},
      {"hfov_deg", [](StereoErrorModel& m, double v) { m.hfov_deg = v; }},
      {"width_px", [](StereoErrorModel& m, double v) { m.width_px = static_cast<int>(v); }},
      {"match_error_px", [](StereoErrorModel& m, double v) { m.match_error_px = v; }},
  };
  EXPECT_NO_THROW(DissertationRig().Check());
  for (const Case& c : cases) {
    for (double bad : {0.0, -1.0, nan, kInf}) {
      const std::string field = c.field;
      if (field == "width_px" && !std::isfinite(bad)) continue;  // an int has no NaN
      StereoErrorModel model = DissertationRig();
      c.spoil(model, bad);
      try {
        model.Check();
        FAIL() << field << " = " << bad << " accepted";
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
      }
      EXPECT_THROW(model.RangeErrorM(1000.0), Error) << field;
    }
  }
  StereoErrorModel wide = DissertationRig();
  wide.hfov_deg = 180.0;
  EXPECT_THROW(wide.Check(), Error);
  EXPECT_THROW(DissertationRig().RangeErrorM(0.0), Error);
  EXPECT_THROW(DissertationRig().RangeAtPercent(-1.0), Error);
}

}  // namespace
}  // namespace lookout
