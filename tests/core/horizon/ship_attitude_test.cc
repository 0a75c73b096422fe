#include "core/horizon/ship_attitude.h"

#include "core/geometry/horizon_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// The line a camera sees for an attitude: the exact expected horizon (sphere, distortion),
// its tangent at u0 and points on it across the image, as a detector reports them.
SeaSkyLine SeenLine(const RigCamera& camera, const Attitude& attitude) {
  const Camera placed = camera.InWorld(attitude);
  const HorizonLine h = ExpectedHorizon(placed);
  SeaSkyLine line;
  line.found = h.in_view;
  line.theta_deg = h.theta_deg;
  line.v_px = h.v_px;
  line.confidence = 1.0;
  for (int k = 0; k <= 16; ++k) {
    const double u = (camera.intrinsics.width_px - 1) * k / 16.0;
    if (const std::optional<double> v = HorizonRowAt(placed, u)) line.support.emplace_back(u, *v);
  }
  return line;
}

StereoRig DissertationRig() {
  return MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(720, 480, 43.0));
}

TEST(AttitudeFromLineClosedForm, MatchesEquations713And714ByHand) {
  RigCamera camera;
  camera.intrinsics.alpha_u = 1100.0;
  camera.intrinsics.alpha_v = 1000.0;
  camera.intrinsics.u0 = 360.0;
  camera.intrinsics.v0 = 240.0;
  SeaSkyLine line;
  line.found = true;
  line.theta_deg = 5.0;      // counter-clockwise on screen
  line.v_px = 240.0 + 50.0;  // 50 px below the centre row
  const Attitude a = AttitudeFromLineClosedForm(camera, 20.0, line);
  // Eq. (7-13): atan(αu tan θH / αv) = atan(1.1 tan 5°) = 5.497075°, starboard down.
  EXPECT_NEAR(a.roll_deg, 5.497075, 1e-5);
  // Eq. (7-14): atan(50 / 1000) = 2.862405°, less the dip at 20 m, 0.143565°: 2.718840° bow up.
  EXPECT_NEAR(a.pitch_deg, 2.718840, 1e-5);
}

TEST(AttitudeFromLineClosedForm, LevelShipSeesTheDippedHorizonAsLevel) {
  const StereoRig rig = DissertationRig();
  const Attitude a = AttitudeFromLineClosedForm(rig.left, rig.HeightM(), SeenLine(rig.left, {}));
  EXPECT_NEAR(a.roll_deg, 0.0, 1e-4);   // the off-centre camera: its "down" leans 4 m / R
  EXPECT_NEAR(a.pitch_deg, 0.0, 2e-4);  // the dip is exact on the optical axis
}

TEST(EstimateAttitude, RecoversRollAndPitchExactlyWithDistortionAndMisalignment) {
  StereoRig rig = DissertationRig();
  rig.left.phi_deg = Eigen::Vector3d(0.4, -0.3, 0.25);
  rig.right.phi_deg = Eigen::Vector3d(-0.2, 0.5, -0.35);
  rig.right.distortion = Distortion{DistortionModel::kOpenCV, -0.12, 0.02, 0.0, 0.0, 0.0};
  double worst_closed_form_deg = 0.0;
  for (const Attitude truth :
       {Attitude{0.0, 0.0}, Attitude{15.0, 3.0}, Attitude{-12.0, -4.0}, Attitude{6.0, 5.0}}) {
    const SeaSkyLine left = SeenLine(rig.left, truth), right = SeenLine(rig.right, truth);
    ASSERT_TRUE(left.found && right.found);
    const AttitudeEstimate both = EstimateAttitude(rig, left, right);
    ASSERT_TRUE(both.valid);
    EXPECT_EQ(both.cameras_used, 2);
    EXPECT_NEAR(both.attitude.roll_deg, truth.roll_deg, 1e-4);
    EXPECT_NEAR(both.attitude.pitch_deg, truth.pitch_deg, 1e-4);
    EXPECT_LT(both.residual_px, 1e-3);
    // Without the points, the straight line alone: the horizon's curvature costs a little.
    SeaSkyLine left_line = left, right_line = right;
    left_line.support.clear();
    right_line.support.clear();
    const AttitudeEstimate straight = EstimateAttitude(rig, left_line, right_line);
    EXPECT_NEAR(straight.attitude.roll_deg, truth.roll_deg, 0.05);
    EXPECT_NEAR(straight.attitude.pitch_deg, truth.pitch_deg, 0.05);
    // One camera is enough: the other lost its line.
    const AttitudeEstimate one = EstimateAttitude(rig, left, SeaSkyLine{});
    EXPECT_EQ(one.cameras_used, 1);
    EXPECT_NEAR(one.attitude.roll_deg, truth.roll_deg, 1e-4);
    EXPECT_NEAR(one.attitude.pitch_deg, truth.pitch_deg, 1e-4);
    // The closed form, with φ "small enough", is near but not exact.
    const Attitude closed = AttitudeFromLineClosedForm(rig.left, rig.HeightM(), left);
    worst_closed_form_deg =
        std::max({worst_closed_form_deg, std::abs(closed.roll_deg - truth.roll_deg),
                  std::abs(closed.pitch_deg - truth.pitch_deg)});
  }
  std::printf("closed form (Eq. 7-13, 7-14) worst error with 0.4 deg misalignment: %.3f deg\n",
              worst_closed_form_deg);
  EXPECT_LT(worst_closed_form_deg, 1.0);
}

TEST(EstimateAttitude, NoLineNoAttitude) {
  const AttitudeEstimate e = EstimateAttitude(DissertationRig(), SeaSkyLine{}, SeaSkyLine{});
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.cameras_used, 0);
}

}  // namespace
}  // namespace lookout
