// Hull markers in the simulator: parsed strictly, carried into the calibration as hull points,
// and drawn where the ground truth says, to a small fraction of a pixel.
#include "core/sim/hull_markers.h"

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/simulate.h"
#include "core/util/check.h"
#include "core/util/resources.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

namespace lookout {
namespace {

Scenario MarkerScenario() { return LoadScenario(ResourcePath("scenarios/hull_markers.yaml")); }

cv::Mat Gray(const cv::Mat& bgr) {
  cv::Mat f, gray;
  bgr.convertTo(f, CV_32FC3);
  cv::transform(f, gray, cv::Matx13f(1.0f, 1.0f, 1.0f));
  return gray;
}

// Sub-pixel position of a step edge crossing the 7 samples around `centre` along one axis:
// the bright side's share of them (the lens blur keeps the integral), dark and bright levels
// taken `reach` samples out. `along_u`: samples along a row (a near-vertical edge).
double EdgePosition(const cv::Mat& gray, int row, int col, bool along_u, int reach) {
  const auto at = [&](int k) {
    return along_u ? gray.at<float>(row, col + k) : gray.at<float>(row + k, col);
  };
  const double before = at(-reach), after = at(reach);
  double share = 0.0;  // of the "after" level, over samples -3..3
  for (int k = -3; k <= 3; ++k) share += (at(k) - before) / (after - before);
  return (along_u ? col : row) + 3.5 - share;
}

// One of the checker's middle lines (`vertical`: the one that is vertical when the checker is
// not turned) as the camera sees it: u = a + b v for the vertical one, v = a + b u otherwise.
Eigen::Vector2d ProjectedLine(const RigCamera& camera, const HullMarkerSpec& m, bool vertical) {
  const double c = std::cos(DegToRad(m.turn_deg)), s = std::sin(DegToRad(m.turn_deg));
  Eigen::Vector2d px[2];
  for (int k = 0; k < 2; ++k) {
    const double t = (k ? 0.3 : -0.3) * m.size_m;
    // The checker's axes turned back onto the board (CheckerCoordinates inverted).
    const Eigen::Vector2d q = vertical ? Eigen::Vector2d(0.0, t) : Eigen::Vector2d(t, 0.0);
    const Eigen::Vector2d p(c * q.x() - s * q.y(), s * q.x() + c * q.y());
    px[k] = *camera.InShip().Project(m.position_ship_m + Eigen::Vector3d(p.x(), p.y(), 0.0));
  }
  const int i = vertical ? 0 : 1, j = 1 - i;  // i: the coordinate given as a function of j
  const double b = (px[1](i) - px[0](i)) / (px[1](j) - px[0](j));
  return {px[0](i) - b * px[0](j), b};
}

struct LineCheck {
  double worst_px = 0.0;
  Eigen::Vector2d fitted;  // a, b of the measured line
};

// Measures the edge along each row (or column) 4 px and more off the centre, against the
// projected line; fits a line to the measurements.
LineCheck MeasureLine(const cv::Mat& gray, const Eigen::Vector2d& centre,
                      const Eigen::Vector2d& line, bool vertical, int half_board) {
  LineCheck check;
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  const int c0 = static_cast<int>(std::lround(vertical ? centre.y() : centre.x()));
  for (int k = 4; k <= half_board - 5; ++k) {
    for (int sign : {-1, 1}) {
      const int j = c0 + sign * k;  // the row (vertical line) or column
      const double predicted = line(0) + line(1) * j;
      const int i = static_cast<int>(std::lround(predicted));
      const double measured =
          vertical ? EdgePosition(gray, j, i, true, 6) : EdgePosition(gray, i, j, false, 6);
      check.worst_px = std::max(check.worst_px, std::abs(measured - predicted));
      const Eigen::Vector2d r(1.0, j);
      a += r * r.transpose();
      rhs += r * measured;
    }
  }
  check.fitted = a.inverse() * rhs;
  return check;
}

TEST(HullMarkers, ParsedStrictlyWithNamedErrors) {
  const Scenario s = MarkerScenario();
  ASSERT_EQ(s.rig.hull_markers.size(), 4u);
  EXPECT_EQ(s.rig.hull_markers[0].name, "bow_port");
  EXPECT_DOUBLE_EQ(s.rig.hull_markers[0].position_ship_m.x(), -12.0);
  EXPECT_DOUBLE_EQ(s.rig.hull_markers[1].size_m, 1.8);
  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      ParseScenario(yaml, "m.yaml");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("rig: {hull_markers: [{name: a, position_ship_m: [0, 8, 60], size: 2}]}\n")
                .find("rig.hull_markers[0].size"),
            std::string::npos);
  EXPECT_NE(error_of("rig: {hull_markers: [{name: a, position_ship_m: [0, 8]}]}\n")
                .find("rig.hull_markers[0].position_ship_m"),
            std::string::npos);
  EXPECT_NE(error_of("rig: {hull_markers: [{name: a, position_ship_m: [0, 8, 60]},"
                     " {name: a, position_ship_m: [5, 8, 60]}]}\n")
                .find("rig.hull_markers[1].name"),
            std::string::npos);
  // None by default: no hull points, so calibrations stay as they were.
  EXPECT_TRUE(ScenarioRig(ParseScenario("seed: 3\n", "none.yaml")).hull_points.empty());
}

TEST(HullMarkers, CalibrationCarriesThemAsHullPoints) {
  const Scenario s = MarkerScenario();
  const StereoRig rig = ScenarioRig(s);
  ASSERT_EQ(rig.hull_points.size(), 4u);
  for (const HullPoint& p : rig.hull_points) {
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HullPoint::View& view = side == Side::kLeft ? p.left : p.right;
      ASSERT_TRUE(view.seen) << p.name << " " << SideName(side);
      // Calibrated pixel: the misaligned camera, no vibration.
      EXPECT_LT((*rig.camera(side).InShip().Project(p.position_ship_m) - view.pixel).norm(), 1e-9);
      // Well below the sea-sky line (about v0 + 2 px here): 10 deg and more.
      EXPECT_GT(view.pixel.y(), 239.5 + 150.0) << p.name;
      EXPECT_EQ(view.template_file, HullTemplateFileName(p.name, side));
    }
  }
  // The rig file round trip keeps them.
  const StereoRig back = ParseRig(RigToYaml(rig), "rig.yaml");
  ASSERT_EQ(back.hull_points.size(), 4u);
  EXPECT_NEAR(back.hull_points[2].right.pixel.x(), rig.hull_points[2].right.pixel.x(), 1e-9);
  EXPECT_EQ(back.hull_points[2].right.template_file, rig.hull_points[2].right.template_file);
}

TEST(HullMarkers, DrawnWhereTheTruthSays) {
  // No sensor noise: this checks the geometry of the drawing, not a detector.
  Scenario s = MarkerScenario();
  s.environment.noise_sigma = 0.0;
  const StereoSimulator sim(s);
  double worst = 0.0, sum_sq = 0.0, worst_edge = 0.0;
  int n = 0;
  for (int frame : {0, 3, 7}) {
    const SimulatedFrame out = sim.Render(frame);
    const nlohmann::json truth = nlohmann::json::parse(out.truth_json);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const nlohmann::json& cam = truth["cameras"][SideName(side)];
      ASSERT_TRUE(cam.contains("phi_deg"));
      const Eigen::Vector3d phi(cam["phi_deg"][0], cam["phi_deg"][1], cam["phi_deg"][2]);
      EXPECT_GT((phi - sim.scene().rig().camera(side).phi_deg).norm(), 1e-4) << "vibration applied";
      const cv::Mat gray = Gray(side == Side::kLeft ? out.frame.left : out.frame.right);
      for (const HullMarkerSpec& m : s.rig.hull_markers) {
        const nlohmann::json& px = cam["hull_markers"][m.name];
        const Eigen::Vector2d truth_px(px[0], px[1]);
        // The truth pixel is the vibrating camera's projection of the board centre.
        RigCamera real = sim.scene().rig().camera(side);
        real.phi_deg = phi;
        EXPECT_LT((*real.InShip().Project(m.position_ship_m) - truth_px).norm(), 1e-6);
        const int half_board = static_cast<int>(0.5 * real.intrinsics.alpha_u * m.size_m /
                                                (m.position_ship_m.z() - real.position_ship_m.z()));
        // Each edge of the checker's cross where the vibrating camera puts it...
        const LineCheck vertical =
            MeasureLine(gray, truth_px, ProjectedLine(real, m, true), true, half_board);
        const LineCheck horizontal =
            MeasureLine(gray, truth_px, ProjectedLine(real, m, false), false, half_board);
        worst_edge = std::max({worst_edge, vertical.worst_px, horizontal.worst_px});
        // ...and where the two measured lines meet, the centre.
        double u = truth_px.x(), v = truth_px.y();
        for (int it = 0; it < 10; ++it) {
          u = vertical.fitted(0) + vertical.fitted(1) * v;
          v = horizontal.fitted(0) + horizontal.fitted(1) * u;
        }
        const double err = (Eigen::Vector2d(u, v) - truth_px).norm();
        worst = std::max(worst, err);
        sum_sq += err * err;
        ++n;
        EXPECT_LT(err, 0.02) << m.name << " " << SideName(side) << " frame " << frame;
      }
    }
  }
  EXPECT_LT(worst_edge, 0.05);
  std::printf(
      "hull markers drawn: centre error rms %.4f px, worst %.4f px over %d views;"
      " worst edge row %.4f px\n",
      std::sqrt(sum_sq / n), worst, n, worst_edge);
}

TEST(HullMarkers, SameSeedSameImages) {
  const Scenario s = MarkerScenario();
  const SimulatedFrame a = StereoSimulator(s).Render(2), b = StereoSimulator(s).Render(2);
  EXPECT_EQ(cv::norm(a.frame.left, b.frame.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.frame.right, b.frame.right, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.truth_json, b.truth_json);
}

TEST(HullMarkers, RecordingHoldsTemplatesNextToTheCalibration) {
  cv::setNumThreads(2);
  Scenario s = MarkerScenario();
  s.targets.clear();
  const std::string dir =
      (std::filesystem::temp_directory_path() / "lookout_hull_markers_rec").string();
  std::filesystem::remove_all(dir);
  SimulateOptions options;
  options.max_frames = 1;
  ASSERT_EQ(SimulateRecording(s, dir, options), 1);
  const StereoRig rig = LoadRig(dir + "/" + recording_files::kCalibration);
  ASSERT_EQ(rig.hull_points.size(), 4u);
  for (size_t k = 0; k < rig.hull_points.size(); ++k) {
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HullPoint::View& view =
          side == Side::kLeft ? rig.hull_points[k].left : rig.hull_points[k].right;
      const cv::Mat t = cv::imread(dir + "/" + view.template_file, cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(t.empty()) << view.template_file;
      // The inner 60 % of a ~30 px board, centred on the calibrated pixel.
      EXPECT_EQ(t.cols, 2 * HullTemplateHalfPx(rig.camera(side), s.rig.hull_markers[k]) + 1);
      EXPECT_GE(t.cols, 17) << view.template_file;
      EXPECT_EQ(t.rows, t.cols);
      // Only the checker: dark and bright quadrants, nothing in between but the cross.
      const cv::Mat g = Gray(t);
      const int q = t.cols / 4, c = t.cols - 1 - q;
      const float tl = g.at<float>(q, q), tr = g.at<float>(q, c);
      const float bl = g.at<float>(c, q), br = g.at<float>(c, c);
      EXPECT_GT(tr, 4.0f * tl) << view.template_file;
      EXPECT_GT(bl, 4.0f * br) << view.template_file;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lookout
