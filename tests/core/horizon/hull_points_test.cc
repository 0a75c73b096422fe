// The hull-point tracker against the simulator's ground truth (ch. 7.2.2): strong per-frame
// vibration (0.05° s.d. per angle and camera) on a rolling, pitching ship, four hull markers.
#include "core/horizon/hull_points.h"

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/simulate.h"
#include "core/util/check.h"
#include "core/util/resources.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

constexpr int kFrames = 40;

struct TruthView {
  Eigen::Vector3d phi_deg;
  std::map<std::string, Eigen::Vector2d> markers;
};

TruthView ReadTruth(const std::string& truth_json, Side side) {
  const nlohmann::json cam = nlohmann::json::parse(truth_json)["cameras"][SideName(side)];
  TruthView t;
  t.phi_deg = Eigen::Vector3d(cam["phi_deg"][0], cam["phi_deg"][1], cam["phi_deg"][2]);
  for (const auto& [name, px] : cam["hull_markers"].items())
    t.markers[name] = Eigen::Vector2d(px[0], px[1]);
  return t;
}

HullTemplates TemplatesOf(const StereoSimulator& sim) {
  HullTemplates t;
  t.images = sim.RenderHullTemplates();
  return t;
}

struct Rms {
  double sum_sq = 0.0, worst = 0.0;
  int n = 0;
  void Add(double e) {
    sum_sq += e * e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  double value() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
};

// Renders the scenario's first kFrames frames once for all tests here (about 10 s).
class HullPointsSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cv::setNumThreads(2);
    scenario_ = new Scenario(LoadScenario(ResourcePath("scenarios/hull_markers.yaml")));
    sim_ = new StereoSimulator(*scenario_);
    frames_ = new std::vector<SimulatedFrame>();
    for (int f = 0; f < kFrames; ++f) frames_->push_back(sim_->Render(f));
  }
  static void TearDownTestSuite() {
    delete frames_;
    delete sim_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static StereoSimulator* sim_;
  static std::vector<SimulatedFrame>* frames_;
};
Scenario* HullPointsSim::scenario_ = nullptr;
StereoSimulator* HullPointsSim::sim_ = nullptr;
std::vector<SimulatedFrame>* HullPointsSim::frames_ = nullptr;

struct Figures {
  Rms pixel_error;     // per point and axis
  Rms phi_error[3];    // per angle, both cameras
  Rms relative[3];     // left minus right, per angle
  Rms uncorrected[3];  // the calibrated φ against the truth
  double update_ms = 0.0;
};

Figures RunTracker(const std::vector<SimulatedFrame>& frames, HullPointTracker* tracker,
                   const HullPointOptions& options, const StereoRig& rig) {
  Figures fig;
  double total_ms = 0.0;
  for (const SimulatedFrame& f : frames) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::array<CameraRotation, 2> rot = tracker->Update(f.frame, options);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    Eigen::Vector3d error[2];
    for (Side side : {Side::kLeft, Side::kRight}) {
      const int c = static_cast<int>(side);
      const TruthView truth = ReadTruth(f.truth_json, side);
      EXPECT_TRUE(rot[c].measured) << "frame " << f.frame.index << " " << SideName(side);
      for (const HullPointFix& fix : rot[c].points) {
        EXPECT_TRUE(fix.found && fix.used) << fix.name << ": " << fix.failure;
        const Eigen::Vector2d d = fix.pixel - truth.markers.at(fix.name);
        fig.pixel_error.Add(d.x());
        fig.pixel_error.Add(d.y());
      }
      error[c] = rot[c].phi_deg - truth.phi_deg;
      const Eigen::Vector3d before = rig.camera(side).phi_deg - truth.phi_deg;
      for (int k = 0; k < 3; ++k) {
        fig.phi_error[k].Add(error[c](k));
        fig.uncorrected[k].Add(before(k));
      }
    }
    for (int k = 0; k < 3; ++k) fig.relative[k].Add(error[0](k) - error[1](k));
  }
  fig.update_ms = total_ms / frames.size();
  return fig;
}

void Print(const char* label, const Figures& f) {
  std::printf("%s: marker error rms %.4f px (worst %.4f) over %d coordinates\n", label,
              f.pixel_error.value(), f.pixel_error.worst, f.pixel_error.n);
  std::printf("%s: phi error rms x %.5f y %.5f z %.5f deg (uncorrected x %.4f y %.4f z %.4f)\n",
              label, f.phi_error[0].value(), f.phi_error[1].value(), f.phi_error[2].value(),
              f.uncorrected[0].value(), f.uncorrected[1].value(), f.uncorrected[2].value());
  std::printf("%s: left-right rms x %.5f y (relative yaw) %.5f z %.5f deg; Update %.3f ms/frame\n",
              label, f.relative[0].value(), f.relative[1].value(), f.relative[2].value(),
              f.update_ms);
}

TEST_F(HullPointsSim, RecoversEachCamerasRotationUnderVibration) {
  const StereoRig& rig = sim_->scene().rig();
  HullPointTracker tracker(rig, TemplatesOf(*sim_));
  ASSERT_TRUE(tracker.enabled());
  const Figures fig = RunTracker(*frames_, &tracker, HullPointOptions{}, rig);
  Print("gauss-newton", fig);
  RecordProperty("marker_error_rms_px", std::to_string(fig.pixel_error.value()));
  RecordProperty("relative_yaw_rms_deg", std::to_string(fig.relative[1].value()));
  EXPECT_LT(fig.pixel_error.value(), 0.02);  // goal 0.05 px; measured about 0.009
  EXPECT_LT(fig.pixel_error.worst, 0.06);
  // The vibration is really there and is taken out.
  EXPECT_GT(fig.uncorrected[1].value(), 0.03);
  EXPECT_LT(fig.phi_error[0].value(), 0.005);  // pitch φx
  EXPECT_LT(fig.phi_error[1].value(), 0.005);  // yaw φy
  EXPECT_LT(fig.phi_error[2].value(), 0.005);  // roll about the optical axis φz
  EXPECT_LT(fig.relative[1].value(), 0.005);   // what limits range (Eq. 4-3)
}

TEST_F(HullPointsSim, ParabolaAloneIsCoarser) {
  const StereoRig& rig = sim_->scene().rig();
  HullPointTracker tracker(rig, TemplatesOf(*sim_));
  HullPointOptions options;
  options.subpixel = HullSubPixel::kParabola;
  options.outlier_px = 2.0;  // the parabola's own bias is larger than the default allows
  const Figures fig = RunTracker(*frames_, &tracker, options, rig);
  Print("parabola", fig);
  EXPECT_LT(fig.pixel_error.value(), 0.03);
  EXPECT_LT(fig.phi_error[2].value(), 0.005);
}

// Paints over the given markers in one image, as spray or a person in front of them would.
void Cover(cv::Mat* image, const std::map<std::string, Eigen::Vector2d>& markers,
           const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const Eigen::Vector2d px = markers.at(name);
    cv::rectangle(*image,
                  cv::Rect(static_cast<int>(px.x()) - 18, static_cast<int>(px.y()) - 18, 37, 37),
                  cv::Scalar(90, 100, 110), cv::FILLED);
  }
}

TEST_F(HullPointsSim, HiddenMarkersKeepTheLastGoodRotation) {
  const StereoRig& rig = sim_->scene().rig();
  HullPointTracker tracker(rig, TemplatesOf(*sim_));
  const HullPointOptions options;
  std::array<CameraRotation, 2> last;
  for (int f = 0; f < 5; ++f) last = tracker.Update((*frames_)[f].frame, options);
  // Three of four hidden on the left: held at the last good rotation; the right goes on.
  SimulatedFrame hidden = (*frames_)[5];
  hidden.frame.left = hidden.frame.left.clone();
  Cover(&hidden.frame.left, ReadTruth(hidden.truth_json, Side::kLeft).markers,
        {"bow_port", "foremast_port", "bow_starboard"});
  std::array<CameraRotation, 2> rot = tracker.Update(hidden.frame, options);
  EXPECT_TRUE(rot[0].held);
  EXPECT_FALSE(rot[0].measured);
  EXPECT_EQ(rot[0].phi_deg, last[0].phi_deg);
  int found = 0;
  for (const HullPointFix& fix : rot[0].points) {
    found += fix.found;
    EXPECT_FALSE(fix.used);
    EXPECT_FALSE(fix.failure.empty()) << fix.name;
  }
  EXPECT_EQ(found, 1);
  EXPECT_TRUE(rot[1].measured);
  EXPECT_LT(
      (rot[1].phi_deg - ReadTruth(hidden.truth_json, Side::kRight).phi_deg).cwiseAbs().maxCoeff(),
      0.01);
  // Two hidden: still measured from the other two.
  hidden = (*frames_)[6];
  hidden.frame.left = hidden.frame.left.clone();
  Cover(&hidden.frame.left, ReadTruth(hidden.truth_json, Side::kLeft).markers,
        {"bow_port", "bow_starboard"});
  rot = tracker.Update(hidden.frame, options);
  EXPECT_TRUE(rot[0].measured);
  const Eigen::Vector3d err = rot[0].phi_deg - ReadTruth(hidden.truth_json, Side::kLeft).phi_deg;
  std::printf("two points only: phi error x %.5f y %.5f z %.5f deg\n", err.x(), err.y(), err.z());
  EXPECT_LT(err.head<2>().cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT(std::abs(err.z()), 0.05);  // two points 130 px apart: roll is weakly fixed
  // And back: all found again.
  rot = tracker.Update((*frames_)[7].frame, options);
  EXPECT_TRUE(rot[0].measured && rot[1].measured);
}

TEST_F(HullPointsSim, OneDisplacedPointIsLeftOut) {
  // Hull flex moved one mark 0.15 m from where the calibration says it is (~2 px).
  StereoRig rig = sim_->scene().rig();
  rig.hull_points[1].position_ship_m.y() += 0.15;
  HullPointTracker tracker(rig, TemplatesOf(*sim_));
  Rms phi;
  for (int f = 0; f < 10; ++f) {
    const std::array<CameraRotation, 2> rot =
        tracker.Update((*frames_)[f].frame, HullPointOptions{});
    for (Side side : {Side::kLeft, Side::kRight}) {
      const CameraRotation& r = rot[static_cast<int>(side)];
      ASSERT_TRUE(r.measured);
      EXPECT_FALSE(r.points[1].used) << "frame " << f;
      EXPECT_NE(r.points[1].failure.find("outlier"), std::string::npos) << r.points[1].failure;
      EXPECT_GT(r.points[1].residual_px, 1.0);
      EXPECT_LT(r.rms_px, 0.1);
      const Eigen::Vector3d e = r.phi_deg - ReadTruth((*frames_)[f].truth_json, side).phi_deg;
      for (int k = 0; k < 2; ++k) phi.Add(e(k));
    }
  }
  std::printf("one outlier left out: phi x, y error rms %.5f deg\n", phi.value());
  EXPECT_LT(phi.value(), 0.006);
}

TEST_F(HullPointsSim, LoadsTemplatesFromARecording) {
  Scenario s = *scenario_;
  s.targets.clear();
  const std::string dir =
      (std::filesystem::temp_directory_path() / "lookout_hull_points_rec").string();
  std::filesystem::remove_all(dir);
  SimulateOptions sim_options;
  sim_options.max_frames = 1;
  SimulateRecording(s, dir, sim_options);
  const StereoRig rig = LoadRig(dir + "/" + recording_files::kCalibration);
  HullPointTracker tracker(rig, dir);
  EXPECT_TRUE(tracker.enabled());
  RecordingReader reader(dir);
  StereoFrame frame;
  ASSERT_TRUE(reader.ReadNext(&frame));
  const std::array<CameraRotation, 2> rot = tracker.Update(frame, HullPointOptions{});
  EXPECT_TRUE(rot[0].measured && rot[1].measured);
  // A missing template names the file, the point and the camera.
  std::filesystem::remove(dir + "/" + rig.hull_points[2].right.template_file);
  try {
    HullPointTracker broken(rig, dir);
    ADD_FAILURE() << "no error for a missing template";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("foremast_starboard"), std::string::npos) << what;
    EXPECT_NE(what.find("right camera"), std::string::npos) << what;
    EXPECT_NE(what.find(rig.hull_points[2].right.template_file), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(HullPointTracker, WithoutHullPointsNothingIsMeasured) {
  const StereoRig rig = MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(720, 480, 43.0));
  HullPointTracker tracker(rig);
  EXPECT_FALSE(tracker.enabled());
  StereoFrame frame;
  frame.left = cv::Mat(480, 720, CV_8UC3, cv::Scalar::all(100));
  frame.right = frame.left;
  const std::array<CameraRotation, 2> rot = tracker.Update(frame, HullPointOptions{});
  for (const CameraRotation& r : rot) {
    EXPECT_FALSE(r.measured);
    EXPECT_FALSE(r.held);
    EXPECT_EQ(r.phi_deg, Eigen::Vector3d::Zero());
  }
}

std::string ErrorOf(const StereoRig& rig, const HullTemplates& templates) {
  try {
    HullPointTracker tracker(rig, templates);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(HullPointTracker, BadPointsAreNamed) {
  StereoRig rig = MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(720, 480, 43.0));
  cv::Mat checker(19, 19, CV_8UC3, cv::Scalar::all(20));
  checker(cv::Rect(10, 0, 9, 10)).setTo(cv::Scalar::all(220));
  checker(cv::Rect(0, 10, 10, 9)).setTo(cv::Scalar::all(220));
  // Two points 2 cm apart on the hull: the left camera's roll is not fixed by them.
  for (double x : {-4.0, -3.98}) {
    HullPoint p;
    p.name = x < -3.99 ? "a" : "b";
    p.position_ship_m = Eigen::Vector3d(x, 10.0, 55.0);
    p.left.seen = true;
    p.left.pixel = *rig.left.InShip().Project(p.position_ship_m);
    p.left.template_file = p.name + ".png";
    rig.hull_points.push_back(p);
  }
  HullTemplates templates;
  templates.images.assign(2, {checker, cv::Mat()});
  std::string what = ErrorOf(rig, templates);
  EXPECT_NE(what.find("left camera"), std::string::npos) << what;
  EXPECT_NE(what.find("too close together"), std::string::npos) << what;
  // A flat template names its point and camera.
  templates.images[1][0] = cv::Mat(19, 19, CV_8UC3, cv::Scalar::all(90));
  rig.hull_points[1].position_ship_m.x() = 4.0;
  rig.hull_points[1].left.pixel = *rig.left.InShip().Project(rig.hull_points[1].position_ship_m);
  what = ErrorOf(rig, templates);
  EXPECT_NE(what.find("hull point 'b' (left camera)"), std::string::npos) << what;
  EXPECT_NE(what.find("flat"), std::string::npos) << what;
  // A pixel outside the image, too.
  templates.images[1][0] = checker;
  rig.hull_points[1].left.pixel = Eigen::Vector2d(800.0, 100.0);
  what = ErrorOf(rig, templates);
  EXPECT_NE(what.find("hull point 'b' (left camera)"), std::string::npos) << what;
  EXPECT_NE(what.find("outside"), std::string::npos) << what;
}

}  // namespace
}  // namespace lookout
