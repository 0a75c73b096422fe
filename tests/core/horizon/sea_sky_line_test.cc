// Sea-sky line detection against the simulator's exact horizon and against real sea images.
// Each test prints the errors it measured, so they can be quoted.
#include "core/horizon/sea_sky_line.h"

#include "core/geometry/horizon_geometry.h"
#include "core/sim/frame_renderer.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

struct Truth {
  bool in_view = false;
  double theta_deg = 0.0;
  double v_px = 0.0;
};

Truth LeftTruth(const SimulatedFrame& frame) {
  const auto h = nlohmann::json::parse(frame.truth_json)["cameras"]["left"]["horizon"];
  return {h["in_view"].get<bool>(), h["theta_deg"].get<double>(), h["v_px"].get<double>()};
}

// A 720x480 scene with sun glitter, waves and sensor noise; roll and pitch at their amplitude
// at t = 0 (phase 90).
Scenario SeaScenario(double roll_deg, double pitch_deg, double height_m,
                     double sun_azimuth_deg = 40.0, double glitter = 1.0) {
  char yaml[1024];
  std::snprintf(yaml, sizeof(yaml),
                "duration_s: 3\nfps: 10\nseed: 11\n"
                "rig: {height_m: %g}\n"
                "own_ship: {roll: {amplitude_deg: %g, period_s: 8, phase_deg: 90},"
                " pitch: {amplitude_deg: %g, period_s: 12, phase_deg: 90}}\n"
                "environment: {sun: {elevation_deg: 25, azimuth_deg: %g}, sea_state: 4,"
                " glitter: %g, clouds: 0.3, noise_sigma: 1.5}\n",
                height_m, std::abs(roll_deg), std::abs(pitch_deg), sun_azimuth_deg, glitter);
  Scenario s = ParseScenario(yaml, "horizon_test.yaml");
  // A negative amplitude is the same sinusoid half a period later: flip the phase instead.
  if (roll_deg < 0) s.own_ship.roll.phase_deg = -90.0;
  if (pitch_deg < 0) s.own_ship.pitch.phase_deg = -90.0;
  return s;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

struct Errors {
  std::vector<double> position_px, angle_deg;
  int missed = 0;
  void Add(const SeaSkyLine& line, const Truth& truth) {
    if (!line.found) {
      ++missed;
      return;
    }
    position_px.push_back(std::abs(line.v_px - truth.v_px));
    angle_deg.push_back(std::abs(line.theta_deg - truth.theta_deg));
  }
  void Print(const char* label) const {
    std::printf(
        "%-34s n=%2zu missed=%d  position median %.3f max %.3f px  angle median %.4f max %.4f "
        "deg\n",
        label, position_px.size(), missed, Median(position_px), Max(position_px), Median(angle_deg),
        Max(angle_deg));
  }
};

TEST(SeaSkyLineOptions, CheckNamesTheField) {
  SeaSkyLineOptions ok;
  EXPECT_NO_THROW(ok.Check());
  const auto message = [](SeaSkyLineOptions o) {
    try {
      o.Check();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SeaSkyLineOptions o;
  o.max_theta_deg = 60.0;
  EXPECT_NE(message(o).find("sea_sky_line.max_theta_deg"), std::string::npos);
  o = {};
  o.theta_step_deg = 0.0;
  EXPECT_NE(message(o).find("sea_sky_line.theta_step_deg"), std::string::npos);
  o = {};
  o.high_contrast = 10.0;  // below low_contrast
  EXPECT_NE(message(o).find("sea_sky_line.high_contrast"), std::string::npos);
  o = {};
  o.inlier_threshold_px = std::nan("");
  EXPECT_NE(message(o).find("sea_sky_line.inlier_threshold_px"), std::string::npos);
  o = {};
  o.smoothing.bilateral_diameter_px = 4;
  EXPECT_NE(message(o).find("smoothing.bilateral_diameter_px"), std::string::npos);
  o = {};
  o.coarse_width_px = 10;
  EXPECT_NE(message(o).find("sea_sky_line.coarse_width_px"), std::string::npos);
}

TEST(SeaSkyLineDetector, RejectsImagesOfAnotherType) {
  SeaSkyLineDetector detector(10.0);
  EXPECT_THROW(detector.Detect(cv::Mat(), {}), Error);
  EXPECT_THROW(detector.Detect(cv::Mat(100, 100, CV_32FC1, cv::Scalar(0)), {}), Error);
}

// Roll up to ±15°, three pitches, three camera heights, strong glitter; one frame each, found
// from scratch (no prediction).
TEST(SeaSkyLineDetector, SimulatedHorizonToSubPixel) {
  Errors all, hough_only;
  for (double height : {5.0, 20.0, 50.0}) {
    for (double pitch : {-3.0, 0.0, 3.0}) {
      Errors condition;
      for (double roll : {-15.0, -8.0, 0.0, 4.0, 15.0}) {
        const StereoSimulator sim(SeaScenario(roll, pitch, height));
        const SimulatedFrame frame = sim.Render(0);
        const Truth truth = LeftTruth(frame);
        ASSERT_TRUE(truth.in_view);
        SeaSkyLineDetector detector(sim.scene().rig().left.intrinsics.u0);
        const SeaSkyLine line = detector.Detect(frame.frame.left, {});
        EXPECT_TRUE(line.found) << "height " << height << " pitch " << pitch << " roll " << roll
                                << ": " << line.reason;
        condition.Add(line, truth);
        all.Add(line, truth);
        SeaSkyLineOptions coarse;
        coarse.refine = false;
        SeaSkyLineDetector hough(sim.scene().rig().left.intrinsics.u0);
        hough_only.Add(hough.Detect(frame.frame.left, coarse), truth);
      }
      char label[96];
      std::snprintf(label, sizeof(label), "height %2.0f m pitch %+2.0f deg roll +-15", height,
                    pitch);
      condition.Print(label);
    }
  }
  all.Print("all conditions (refined)");
  hough_only.Print("all conditions (Hough only, ch. 7.3)");
  EXPECT_EQ(all.missed, 0);
  EXPECT_LE(Median(all.position_px), 0.5);
  EXPECT_LE(Median(all.angle_deg), 0.05);
  EXPECT_LE(Max(all.position_px), 1.5);
  EXPECT_LE(Max(all.angle_deg), 0.2);
}

// A 300 m cargo ship broadside at 1 km to starboard hides over a third of the line on one side:
// a plain fit to the columns' edges would tilt towards its hull; the robust fit does not.
TEST(SeaSkyLineDetector, ShipOnTheHorizonDoesNotTiltTheLine) {
  Errors errors;
  double hidden_share = 0.0;
  for (double roll : {-5.0, 0.0, 5.0}) {
    Scenario s = SeaScenario(roll, 0.0, 20.0);
    TargetSpec ship;
    ship.name = "cargo";
    ship.type = VesselType::kCargo;
    ship.length_m = 300.0;
    ship.height_m = 40.0;
    ship.start_x_m = 170.0;
    ship.start_z_m = 1000.0;
    ship.course_deg = 90.0;
    s.targets.push_back(ship);
    const StereoSimulator sim(s);
    const SimulatedFrame frame = sim.Render(0);
    const nlohmann::json truth_json = nlohmann::json::parse(frame.truth_json);
    const auto box = truth_json["targets"][0]["views"]["left"]["box_px"];
    hidden_share =
        (std::min(719.0, box[2].get<double>()) - std::max(0.0, box[0].get<double>())) / 720.0;
    SeaSkyLineDetector detector(sim.scene().rig().left.intrinsics.u0);
    const SeaSkyLine line = detector.Detect(frame.frame.left, {});
    ASSERT_TRUE(line.found) << line.reason;
    errors.Add(line, LeftTruth(frame));
    std::printf("roll %+.0f: ship spans %.0f%% of the width, inliers %d, confidence %.2f\n", roll,
                100.0 * hidden_share, line.inliers, line.confidence);
  }
  errors.Print("large ship straddling the line");
  EXPECT_GT(hidden_share, 0.3);
  EXPECT_LE(Max(errors.position_px), 0.5);
  EXPECT_LE(Max(errors.angle_deg), 0.05);
}

// The sun low ahead: the glitter path runs up to the line and is brighter than the sky there, so
// the line changes sign along its length (refine_either_sign), and where the glitter clips the
// edge would move (0.69 px, 0.086 deg before skip_saturated). The goals hold here too.
TEST(SeaSkyLineDetector, SunPathOnTheHorizon) {
  Errors errors;
  for (double roll : {-10.0, 0.0, 10.0}) {
    for (double height : {10.0, 30.0}) {
      const StereoSimulator sim(SeaScenario(roll, 0.0, height, /*sun_azimuth_deg=*/5.0));
      const SimulatedFrame frame = sim.Render(0);
      SeaSkyLineDetector detector(sim.scene().rig().left.intrinsics.u0);
      errors.Add(detector.Detect(frame.frame.left, {}), LeftTruth(frame));
    }
  }
  errors.Print("sun path on the line");
  EXPECT_EQ(errors.missed, 0);
  EXPECT_LE(Median(errors.position_px), 0.5);
  EXPECT_LE(Median(errors.angle_deg), 0.05);
}

// A rolling, pitching ship over 3 s at 10 fps, tracked: each frame's band comes from the last.
TEST(SeaSkyLineDetector, TracksARollingShip) {
  Scenario s = SeaScenario(12.0, 2.0, 20.0);
  s.own_ship.roll.period_s = 6.0;
  const StereoSimulator sim(s);
  SeaSkyLineDetector detector(sim.scene().rig().left.intrinsics.u0);
  Errors errors;
  for (int f = 0; f < sim.FrameCount(); ++f) {
    const SimulatedFrame frame = sim.Render(f);
    errors.Add(detector.Detect(frame.frame.left, {}), LeftTruth(frame));
  }
  errors.Print("tracked, roll 12 deg / 6 s");
  EXPECT_EQ(errors.missed, 0);
  EXPECT_LE(Median(errors.position_px), 0.5);
  EXPECT_LE(Median(errors.angle_deg), 0.05);
  EXPECT_LE(Max(errors.position_px), 1.5);
  detector.Reset();
  EXPECT_TRUE(detector.Detect(sim.Render(0).frame.left, {}).found);
}

TEST(SeaSkyLineDetector, NoHorizonInAUniformOrNoisyImage) {
  SeaSkyLineDetector detector(359.5);
  cv::Mat flat(480, 720, CV_8UC3, cv::Scalar(150, 160, 170));
  SeaSkyLine line = detector.Detect(flat, {});
  EXPECT_FALSE(line.found);
  std::printf("uniform: %s\n", line.reason.c_str());
  cv::Mat noisy(480, 720, CV_8UC3);
  cv::randn(noisy, cv::Scalar(128, 128, 128), cv::Scalar(20, 20, 20));
  line = detector.Detect(noisy, {});
  EXPECT_FALSE(line.found);
  std::printf("noise: %s\n", line.reason.c_str());
  EXPECT_FALSE(line.reason.empty());
}

TEST(SeaSkyLineDetector, NoHorizonWhenOnlySeaOrFogIsInView) {
  // Pitched 25 deg down: the line is far above the top edge; glitter and waves fill the view.
  Scenario down = SeaScenario(3.0, 0.0, 20.0);
  down.rig.tilt_deg = 25.0;
  const StereoSimulator sea_only(down);
  const SimulatedFrame frame = sea_only.Render(0);
  ASSERT_FALSE(LeftTruth(frame).in_view);
  SeaSkyLineDetector detector(sea_only.scene().rig().left.intrinsics.u0);
  SeaSkyLine line = detector.Detect(frame.frame.left, {});
  std::printf("only sea in view: found %d (%s)\n", line.found, line.reason.c_str());
  EXPECT_FALSE(line.found);
  // Fog: the simulator keeps the line's contrast even in thick haze (by design), so fog is
  // made here from a sea frame: washed out towards grey, blurred until no edge is left, noise.
  const StereoSimulator sim(SeaScenario(0.0, 0.0, 20.0));
  cv::Mat fog;
  cv::addWeighted(sim.Render(0).frame.left, 0.15, cv::Mat(480, 720, CV_8UC3, cv::Scalar::all(200)),
                  0.85, 0.0, fog);
  cv::GaussianBlur(fog, fog, cv::Size(0, 0), 20.0);
  cv::Mat noise(fog.size(), CV_16SC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(1.5));
  cv::Mat fog16;
  fog.convertTo(fog16, CV_16SC3);
  fog16 += noise;
  fog16.convertTo(fog, CV_8UC3);
  SeaSkyLineDetector fog_detector(359.5);
  line = fog_detector.Detect(fog, {});
  std::printf("fog: found %d (%s)\n", line.found, line.reason.c_str());
  EXPECT_FALSE(line.found);
}

}  // namespace
}  // namespace lookout
