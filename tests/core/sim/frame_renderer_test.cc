// Ground-truth checks of the simulator's images: edges and the sea-sky line must land where the
// geometry says, to a fraction of a pixel, or nothing measured on them later means anything.
#include "core/sim/frame_renderer.h"

#include "core/geometry/earth.h"
#include "core/geometry/horizon_geometry.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

// A clean scene: no noise, no glitter, no clouds, flat sea; callers add what they test.
Scenario CleanScenario() {
  Scenario s = ParseScenario(
      "duration_s: 1\nfps: 10\nseed: 3\n"
      "rig: {gain_spread: 0}\n"
      "environment: {sun: {elevation_deg: 40, azimuth_deg: 180}, sea_state: 0, glitter: 0,"
      " clouds: 0, noise_sigma: 0, haze_visibility_km: 15}\n",
      "clean.yaml");
  return s;
}

cv::Mat Gray(const cv::Mat& bgr) {
  cv::Mat f;
  bgr.convertTo(f, CV_32FC3);
  cv::Mat gray;
  cv::transform(f, gray, cv::Matx13f(1.0f, 1.0f, 1.0f));
  return gray;
}

TEST(StereoSimulator, VerticalEdgeAtItsSubPixelPosition) {
  // A tall pier straight ahead of the left camera: only its front face shows, so both
  // silhouettes are front-face edges against the sky. Several sub-pixel phases by distance.
  double worst = 0.0;
  for (double z : {480.0, 503.3, 531.7}) {
    Scenario s = CleanScenario();
    TargetSpec pier;
    pier.name = "pier";
    pier.type = VesselType::kPier;
    pier.length_m = 10.0;
    pier.height_m = 70.0;
    pier.start_x_m = -4.07;
    pier.start_z_m = z;
    s.targets.push_back(pier);
    const StereoSimulator sim(s);
    const SimulatedFrame frame = sim.Render(0);
    const cv::Mat gray = Gray(frame.frame.left);
    const Camera camera = sim.scene().CameraAt(Side::kLeft, 0, 0.0);
    const VesselPose pose = sim.scene().VesselAt(0, 0.0);
    const double horizon_v = ExpectedHorizon(camera).v_px;
    for (int sign : {-1, 1}) {
      // The front vertical edge on this side, from the waterline to the top.
      const Eigen::Vector3d bottom =
          pose.position_world + pose.world_from_local * Eigen::Vector3d(sign * 5.0, 0.0, -5.0);
      const Eigen::Vector3d top =
          pose.position_world + pose.world_from_local * Eigen::Vector3d(sign * 5.0, 70.0, -5.0);
      const Eigen::Vector2d pb = *camera.Project(bottom), pt = *camera.Project(top);
      for (int v = static_cast<int>(pt.y()) + 3; v < horizon_v - 4; v += 3) {
        const double f = (v - pb.y()) / (pt.y() - pb.y());
        const double u_true = pb.x() + f * (pt.x() - pb.x());
        const int u = static_cast<int>(std::lround(u_true));
        // Background 5 px outside, face 5 px inside. The lens blur spreads the edge but keeps
        // its integral: the face's share of the seven pixels around it places the edge.
        const float outside = gray.at<float>(v, u + 5 * sign),
                    inside = gray.at<float>(v, u - 5 * sign);
        double covered = 0.0;
        for (int k = u - 3; k <= u + 3; ++k) {
          covered += (gray.at<float>(v, k) - outside) / (inside - outside);
        }
        // The face fills the seven pixels from the edge inwards.
        const double u_measured = sign < 0 ? (u + 3.5) - covered : (u - 3.5) + covered;
        const double err = std::abs(u_measured - u_true);
        worst = std::max(worst, err);
        EXPECT_LT(err, 0.05) << "z " << z << " side " << sign << " row " << v << " true " << u_true
                             << " measured " << u_measured;
      }
    }
  }
  RecordProperty("worst_edge_error_px", std::to_string(worst));
  std::printf("vertical edge: worst error %.4f px\n", worst);
}

// Sub-pixel row of the sea-sky line in one column: the sky share of the rows around it, with
// sky and sea extrapolated linearly from just outside the window.
double MeasuredHorizonRow(const cv::Mat& gray, int u, double v_expected) {
  const int top = static_cast<int>(std::floor(v_expected)) - 4, bottom = top + 8;
  const auto at = [&](int v) { return static_cast<double>(gray.at<float>(v, u)); };
  const double sky1 = at(top - 2), sky0 = at(top - 1);
  const double sea0 = at(bottom + 1), sea1 = at(bottom + 2);
  double sky_rows = 0.0;
  for (int v = top; v <= bottom; ++v) {
    const double sky = sky0 + (sky0 - sky1) * (v - top + 1);
    const double sea = sea0 + (sea0 - sea1) * (bottom + 1 - v);
    sky_rows += std::clamp((at(v) - sea) / (sky - sea), 0.0, 1.0);
  }
  return top - 0.5 + sky_rows;
}

TEST(StereoSimulator, HorizonAtTheAnalyticDip) {
  // The geometry of the line, so a matte sea in clear air: with haze and the Fresnel mirror the
  // sea's brightness changes steeply within the last pixel below the line (as on real video),
  // and a step model of the edge would measure that, not where the sphere is.
  double worst = 0.0;
  for (double height : {5.0, 20.0, 50.0}) {
    for (double roll : {0.0, 10.0}) {
      Scenario s = CleanScenario();
      s.environment.sea_reflection = 0.0;
      s.environment.haze_visibility_km = 1000.0;
      s.rig.height_m = height;
      s.own_ship.roll.amplitude_deg = roll;
      s.own_ship.roll.period_s = 8.0;
      s.own_ship.roll.phase_deg = 90.0;  // at t = 0 the roll is at its amplitude
      const StereoSimulator sim(s);
      const cv::Mat gray = Gray(sim.Render(0).frame.left);
      const Camera camera = sim.scene().CameraAt(Side::kLeft, 0, 0.0);
      // The analytic dip itself: at u0 with no roll the line lies dip * alpha below v0.
      if (roll == 0.0) {
        EXPECT_NEAR(
            ExpectedHorizon(camera).v_px,
            camera.intrinsics().v0 + std::tan(HorizonDipRad(height)) * camera.intrinsics().alpha_v,
            1e-6);
      }
      for (int u = 40; u < gray.cols - 40; u += 40) {
        const std::optional<double> v_true = HorizonRowAt(camera, u);
        ASSERT_TRUE(v_true.has_value());
        const double err = std::abs(MeasuredHorizonRow(gray, u, *v_true) - *v_true);
        worst = std::max(worst, err);
        EXPECT_LT(err, 0.2) << "height " << height << " roll " << roll << " column " << u;
      }
    }
  }
  std::printf("horizon: worst error %.4f px\n", worst);
}

TEST(StereoSimulator, ReferencePointsObeyTheEpipolarGeometry) {
  Scenario s = CleanScenario();
  s.rig.misalignment_deg = 0.3;
  s.own_ship.roll.amplitude_deg = 5.0;
  s.own_ship.pitch.amplitude_deg = 2.0;
  TargetSpec ship;
  ship.name = "ship";
  ship.start_x_m = 150;
  ship.start_z_m = 1200;
  ship.course_deg = 270;
  ship.speed_kn = 12;
  s.targets.push_back(ship);
  const StereoSimulator sim(s);
  const nlohmann::json truth = nlohmann::json::parse(sim.Render(4).truth_json);
  // Cameras from the calibration and the attitude in the truth, as a user of the data would.
  const StereoRig& rig = sim.scene().rig();
  const auto cam = [&](const char* side, const RigCamera& c) {
    const auto& t = truth["cameras"][side];
    return c.InWorld(Attitude{t["roll_deg"], t["pitch_deg"]});
  };
  const Camera left = cam("left", rig.left), right = cam("right", rig.right);
  // Fundamental matrix from the two projection matrices: F = [e']x P' P+.
  const Eigen::Matrix<double, 3, 4> pl = left.ProjectionMatrix(), pr = right.ProjectionMatrix();
  const Eigen::Vector3d e = pr * left.center_world().homogeneous();
  Eigen::Matrix3d ex;
  ex << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
  const Eigen::Matrix<double, 4, 3> pl_pinv = pl.transpose() * (pl * pl.transpose()).inverse();
  const Eigen::Matrix3d f = ex * pr * pl_pinv;
  int checked = 0;
  for (const auto& [name, point] : truth["targets"][0]["points"].items()) {
    ASSERT_FALSE(point["left_px"].is_null()) << name;
    const Eigen::Vector3d xl(point["left_px"][0], point["left_px"][1], 1.0);
    const Eigen::Vector3d xr(point["right_px"][0], point["right_px"][1], 1.0);
    const Eigen::Vector3d line = f * xl;
    const double distance = std::abs(xr.dot(line)) / line.head<2>().norm();
    EXPECT_LT(distance, 1e-6) << name;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(StereoSimulator, SameSeedSameImagesOtherSeedOthers) {
  Scenario s = ParseScenario(
      "duration_s: 1\nseed: 5\nenvironment: {glitter: 1, sea_state: 4}\n"
      "targets: [{start: {x_m: 20, z_m: 900}, course_deg: 90, speed_kn: 10}]\n",
      "seed.yaml");
  const SimulatedFrame a = StereoSimulator(s).Render(3);
  const SimulatedFrame b = StereoSimulator(s).Render(3);
  EXPECT_EQ(cv::norm(a.frame.left, b.frame.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.frame.right, b.frame.right, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.truth_json, b.truth_json);
  s.seed = 6;
  const SimulatedFrame c = StereoSimulator(s).Render(3);
  EXPECT_GT(cv::norm(a.frame.left, c.frame.left, cv::NORM_L1), 0.0);
}

TEST(StereoSimulator, GlitterDiffersBetweenTheViews) {
  Scenario s = CleanScenario();
  s.environment.glitter = 1.0;
  s.environment.sea_state = 4;
  s.environment.sun_azimuth_deg = 0.0;
  s.environment.sun_elevation_deg = 20.0;
  const StereoSimulator sim(s);
  const SimulatedFrame frame = sim.Render(0);
  cv::Mat left_bright, right_bright;
  cv::inRange(frame.frame.left, cv::Scalar(235, 235, 235), cv::Scalar(255, 255, 255), left_bright);
  cv::inRange(frame.frame.right, cv::Scalar(235, 235, 235), cv::Scalar(255, 255, 255),
              right_bright);
  // Where glints are sparse (outside the solid sun path), a glint in the left view is rarely
  // at the same pixel in the right one: independent views coincide at about the local density.
  cv::Mat density;
  cv::boxFilter(left_bright / 255, density, CV_32F, cv::Size(21, 21));
  int sparse = 0, coincident = 0;
  for (int v = 0; v < left_bright.rows; ++v) {
    for (int u = 0; u < left_bright.cols; ++u) {
      if (!left_bright.at<uchar>(v, u) || density.at<float>(v, u) > 0.2f) continue;
      ++sparse;
      coincident += right_bright.at<uchar>(v, u) ? 1 : 0;
    }
  }
  EXPECT_GT(sparse, 200);
  EXPECT_GT(cv::countNonZero(right_bright), 200);
  EXPECT_LT(coincident, 0.35 * sparse) << coincident << " of " << sparse;
}

TEST(StereoSimulator, DistantHullSinksBelowTheHorizon) {
  // A long lens (2.1 deg over 400 px) so that 11 m at 28 km spans 4 px.
  Scenario s = CleanScenario();
  s.rig.camera.width_px = 400;
  s.rig.camera.height_px = 200;
  s.rig.camera.hfov_deg = 2.1;
  TargetSpec ship;
  ship.name = "far";
  ship.length_m = 300;
  ship.height_m = 40;
  ship.start_x_m = 0;
  ship.start_z_m = 28000;  // 12 km past the 16 km horizon of a 20 m eye: ~11 m hidden
  ship.course_deg = 90;
  s.targets.push_back(ship);
  const StereoSimulator sim(s);
  const nlohmann::json truth = nlohmann::json::parse(sim.Render(0).truth_json);
  const auto& t = truth["targets"][0];
  EXPECT_NEAR(t["hidden_height_m"].get<double>(), 11.3, 0.5);
  EXPECT_EQ(t["views"]["left"]["state"], "partly_hull_down");
  // Its visible box ends at the sea-sky line instead of at its waterline.
  const Camera camera = sim.scene().CameraAt(Side::kLeft, 0, 0.0);
  const double bottom = t["views"]["left"]["box_px"][3];
  EXPECT_NEAR(bottom, ExpectedHorizon(camera).v_px, 1.0);
  const Eigen::Vector3d waterline(t["position_m"][0], t["position_m"][1], t["position_m"][2]);
  EXPECT_GT(camera.Project(waterline)->y(), bottom + 3.0);
}

}  // namespace
}  // namespace lookout
