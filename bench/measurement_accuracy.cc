// Accuracy of the measurement chain against ground truth (issue: stereo measurement).
//   build/bench/measurement_accuracy [--frames N] [--json]
// 1. Simulated ships every 250 m out to 4 km, on the dissertation's rig (720x480, 43 deg,
//    8.14 m) and a modern one (1920x1080, 20 deg, 20 m): per 250 m bin the disparity error RMS,
//    the range error RMS in m and %, and Eq. (4-7)/(4-8)'s error for 0.1 px beside them; the
//    share of verified points on targets and of visible targets with a verified point.
// 2. A glitter-heavy scene: the share of verified points on targets, and the disparity error
//    of those matched with the glare cost.
// 3. Middlebury cones and aloe (../shared/data): sub-pixel disparity at salient points against
//    the ground truth, beside OpenCV's StereoSGBM at the same pixels.
#include "core/eval/measurement_score.h"
#include "core/geometry/error_model.h"
#include "core/pipeline/measurement.h"
#include "core/sim/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

struct Bin {
  int n = 0, gross = 0;  // gross: disparity off by more than 1 px
  int depth_edge = 0;    // the window holds depths more than 1 px of disparity apart
  double d_sq = 0, r_sq = 0, r_pct_sq = 0;
  std::vector<double> d_abs;  // for the median
  double Median() {
    if (d_abs.empty()) return 0.0;
    std::nth_element(d_abs.begin(), d_abs.begin() + d_abs.size() / 2, d_abs.end());
    return d_abs[d_abs.size() / 2];
  }
  void AddDisparityError(double error) {
    ++n;
    d_sq += error * error;
    d_abs.push_back(std::abs(error));
    gross += d_abs.back() > 1.0;
  }
  double DisparityRms() const { return std::sqrt(d_sq / std::max(1, n)); }
};

struct RigCase {
  const char* name;
  int width, height;
  double hfov_deg, baseline_m, height_m;
};

// Eight ships a scenario, staggered in bearing so that near ones do not hide far ones.
Scenario RangeLadder(const RigCase& rig, int ladder, double glitter) {
  Scenario s;
  s.duration_s = 100;
  s.seed = 21 + ladder;
  s.rig.camera.width_px = rig.width;
  s.rig.camera.height_px = rig.height;
  s.rig.camera.hfov_deg = rig.hfov_deg;
  s.rig.baseline_m = rig.baseline_m;
  s.rig.height_m = rig.height_m;
  s.environment.glitter = glitter;
  s.environment.sun_azimuth_deg = glitter > 0.5 ? 3.0 : 120.0;
  s.environment.sun_elevation_deg = glitter > 0.5 ? 15.0 : 35.0;
  s.environment.sea_state = glitter > 0.5 ? 4 : 3;
  const double half_fov = 0.5 * rig.hfov_deg;
  for (int i = 0; i < 8; ++i) {
    const int bin = 2 * i + ladder;  // bins 250-500 m .. 3750-4000 m, and one beyond
    const double range = 250.0 * (bin + 1) + 125.0;
    const double bearing = (-0.75 + 1.5 * ((i * 3) % 8) / 7.0) * half_fov;
    TargetSpec t;
    t.name = "ship" + std::to_string(bin);
    t.type =
        i % 3 == 0 ? VesselType::kFerry : (i % 3 == 1 ? VesselType::kCargo : VesselType::kFishing);
    t.length_m = t.type == VesselType::kFishing ? 30.0 : 60.0 + 15.0 * i;
    t.start_x_m = range * std::sin(DegToRad(bearing));
    t.start_z_m = range * std::cos(DegToRad(bearing));
    t.course_deg = i % 2 ? 90.0 : 270.0;
    t.speed_kn = 6.0;
    s.targets.push_back(t);
  }
  s.own_ship.speed_kn = 0.0;
  return s;
}

struct CaseResult {
  std::map<int, Bin> bins;
  Bin glare;  // points matched with the glare cost (saturated templates), all ranges
  int on = 0, off = 0, visible = 0, visible_with_point = 0;
};

void Accumulate(const Scenario& scenario, int frames, CaseResult* out) {
  const StereoSimulator sim(scenario);
  StereoMeasurement measurement(sim.scene().rig());
  const MeasurementOptions options;
  for (int f = 0; f < frames; ++f) {
    const int frame_index = f * 3;
    const SimulatedFrame frame = sim.Render(frame_index);
    const FrameResult result =
        measurement.Measure(frame.frame, sim.scene().AttitudeAt(frame.frame.left_time_s), options);
    const std::vector<PointTruth> truths = ScorePoints(
        sim.scene(), measurement.rectification(), result, frame_index, options.match.window_px / 2);
    std::vector<int> per_vessel(scenario.targets.size(), 0);
    for (size_t i = 0; i < truths.size(); ++i) {
      const PointTruth& t = truths[i];
      if (!t.on_target) {
        ++out->off;
        continue;
      }
      ++out->on;
      ++per_vessel[t.vessel];
      Bin& b = out->bins[static_cast<int>(t.range_m / 250.0)];
      const MeasuredPoint& p = result.points[i];
      b.AddDisparityError(p.match.disparity_px - t.disparity_px);
      b.r_sq += std::pow(p.range_m - t.range_m, 2);
      b.r_pct_sq += std::pow(100.0 * (p.range_m - t.range_m) / t.range_m, 2);
      b.depth_edge += t.depth_span_px > 1.0;
      if (p.match.glare) {
        out->glare.AddDisparityError(p.match.disparity_px - t.disparity_px);
        out->glare.r_pct_sq += std::pow(100.0 * (p.range_m - t.range_m) / t.range_m, 2);
      }
    }
    // Visible targets: the truth says at least 20 pixels of it show in the left image.
    const nlohmann::json truth = nlohmann::json::parse(frame.truth_json);
    for (size_t k = 0; k < scenario.targets.size(); ++k) {
      const auto& view = truth["targets"][k]["views"]["left"];
      if (view.value("pixels", 0) < 20) continue;
      ++out->visible;
      out->visible_with_point += per_vessel[k] > 0 ? 1 : 0;
    }
  }
}

void PrintRig(const RigCase& rig, int frames, bool json_out, nlohmann::json* report) {
  CaseResult r;
  Accumulate(RangeLadder(rig, 0, 0.0), frames, &r);
  Accumulate(RangeLadder(rig, 1, 0.0), frames, &r);
  const StereoErrorModel model{rig.baseline_m, rig.hfov_deg, rig.width, 0.1};
  nlohmann::json bins = nlohmann::json::array();
  if (!json_out) {
    std::printf("\n%s: %dx%d, %.0f deg, baseline %.2f m, %d frames x 2 scenes\n", rig.name,
                rig.width, rig.height, rig.hfov_deg, rig.baseline_m, frames);
    std::printf("  %-11s %6s %11s %10s %7s %7s %11s %8s %13s %9s\n", "range_m", "points",
                "disp_rms_px", "median_px", "gross_%", "edge_%", "range_rms_m", "range_%",
                "theory(0.1)_m", "theory_%");
  }
  for (auto& [index, b] : r.bins) {
    if (index >= 16 || b.n == 0) continue;
    const double centre = 250.0 * index + 125.0;
    const double d = b.DisparityRms(), rm = std::sqrt(b.r_sq / b.n),
                 rp = std::sqrt(b.r_pct_sq / b.n);
    const double tm = model.RangeErrorM(centre), tp = model.RangeErrorPercent(centre);
    const double median = b.Median(), gross = 100.0 * b.gross / b.n,
                 edge = 100.0 * b.depth_edge / b.n;
    if (!json_out) {
      std::printf("  %4.0f-%-6.0f %6d %11.3f %10.3f %7.1f %7.1f %11.1f %8.2f %13.1f %9.2f\n",
                  250.0 * index, 250.0 * (index + 1), b.n, d, median, gross, edge, rm, rp, tm, tp);
    }
    bins.push_back({{"range_from_m", 250 * index},
                    {"points", b.n},
                    {"disparity_rms_px", d},
                    {"disparity_median_px", median},
                    {"gross_percent", gross},
                    {"depth_edge_percent", edge},
                    {"range_rms_m", rm},
                    {"range_rms_percent", rp},
                    {"theory_m", tm},
                    {"theory_percent", tp}});
  }
  const double on_share = double(r.on) / std::max(1, r.on + r.off);
  const double seen_share = double(r.visible_with_point) / std::max(1, r.visible);
  if (!json_out) {
    std::printf("  verified points on targets: %.1f %% (%d of %d)\n", 100 * on_share, r.on,
                r.on + r.off);
    std::printf("  visible targets with a verified point: %.1f %% (%d of %d)\n", 100 * seen_share,
                r.visible_with_point, r.visible);
  }
  (*report)[rig.name] = {
      {"bins", bins}, {"on_target_share", on_share}, {"visible_with_point_share", seen_share}};

  CaseResult g;
  Accumulate(RangeLadder(rig, 0, 1.0), frames, &g);
  const double glitter_share = double(g.on) / std::max(1, g.on + g.off);
  Bin& glare = g.glare;
  if (!json_out) {
    std::printf(
        "  glitter-heavy (sun 15 deg up ahead, sea state 4): %.1f %% of %d verified points on "
        "targets\n",
        100 * glitter_share, g.on + g.off);
    std::printf(
        "    of them matched with the glare cost: %d, disparity RMS %.3f px, median %.3f px, gross "
        "%.1f %%, "
        "range RMS %.2f %%\n",
        glare.n, glare.DisparityRms(), glare.Median(), 100.0 * glare.gross / std::max(1, glare.n),
        std::sqrt(glare.r_pct_sq / std::max(1, glare.n)));
  }
  (*report)[rig.name]["glitter_on_target_share"] = glitter_share;
  (*report)[rig.name]["glitter_glare_points"] = glare.n;
  (*report)[rig.name]["glitter_glare_disparity_rms_px"] = glare.DisparityRms();
}

// Middlebury: salient points of the left image matched by the chain's SSD stage.
void PrintMiddlebury(const std::string& name, const std::string& left_path,
                     const std::string& right_path, const std::string& gt_path, double gt_scale,
                     int max_disparity, bool json_out, nlohmann::json* report) {
  const cv::Mat left = cv::imread(left_path), right = cv::imread(right_path);
  const cv::Mat gt = cv::imread(gt_path, cv::IMREAD_GRAYSCALE);
  if (left.empty() || right.empty() || gt.empty()) {
    std::printf("\n%s: skipped (%s not readable)\n", name.c_str(), left_path.c_str());
    return;
  }
  cv::Mat red;
  cv::extractChannel(left, red, 2);
  const SalientOptions salient;
  const std::vector<SalientPoint> points =
      DetectSalientPoints(Smooth(red, SmoothingOptions{}), salient, cv::Range(0, left.rows));
  MatchOptions options;
  // Disparities 0 .. max_disparity with focal x baseline = 1: range = 1 / disparity.
  options.min_range_m = 1.0 / max_disparity;
  options.max_range_m = 1.0 / 0.5;
  const MatchResult matched = MatchSalientPoints(left, right, points, options, 1.0, 1.0);
  cv::Mat gl, gr, sgbm_disparity;
  cv::cvtColor(left, gl, cv::COLOR_BGR2GRAY);
  cv::cvtColor(right, gr, cv::COLOR_BGR2GRAY);
  const int num = (max_disparity + 15) / 16 * 16;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, num, 5, 8 * 3 * 25, 32 * 3 * 25, 1, 0,
                                                        10, 100, 1, cv::StereoSGBM::MODE_SGBM);
  sgbm->compute(gl, gr, sgbm_disparity);
  int n = 0, ours_05 = 0, ours_1 = 0, sgbm_05 = 0, sgbm_1 = 0, sgbm_valid = 0;
  double ours_abs = 0, sgbm_abs = 0;
  for (const StereoMatch& m : matched.matches) {
    const double truth = gt.at<uchar>(m.v, m.u) / gt_scale;
    if (truth <= 0) continue;
    ++n;
    const double e = std::abs(m.disparity_px - truth);
    ours_abs += e;
    ours_05 += e <= 0.5;
    ours_1 += e <= 1.0;
    const short s = sgbm_disparity.at<short>(m.v, m.u);
    if (s < 0) continue;  // SGBM left it invalid
    ++sgbm_valid;
    const double es = std::abs(s / 16.0 - truth);
    sgbm_abs += es;
    sgbm_05 += es <= 0.5;
    sgbm_1 += es <= 1.0;
  }
  const auto pct = [](int a, int b) { return 100.0 * a / std::max(1, b); };
  if (!json_out) {
    std::printf("\n%s: %zu salient points, %d verified with ground truth\n", name.c_str(),
                points.size(), n);
    std::printf(
        "  ours:        within 0.5 px %5.1f %%, within 1 px %5.1f %%, mean abs error %.3f px\n",
        pct(ours_05, n), pct(ours_1, n), ours_abs / std::max(1, n));
    std::printf(
        "  StereoSGBM:  within 0.5 px %5.1f %%, within 1 px %5.1f %%, mean abs error %.3f px (%d "
        "valid of %d)\n",
        pct(sgbm_05, sgbm_valid), pct(sgbm_1, sgbm_valid), sgbm_abs / std::max(1, sgbm_valid),
        sgbm_valid, n);
  }
  (*report)[name] = {{"verified", n},
                     {"ours_within_0_5", pct(ours_05, n) / 100},
                     {"ours_within_1", pct(ours_1, n) / 100},
                     {"ours_mae_px", ours_abs / std::max(1, n)},
                     {"sgbm_within_0_5", pct(sgbm_05, sgbm_valid) / 100},
                     {"sgbm_within_1", pct(sgbm_1, sgbm_valid) / 100},
                     {"sgbm_mae_px", sgbm_abs / std::max(1, sgbm_valid)}};
}

}  // namespace
}  // namespace lookout

int main(int argc, char** argv) {
  int frames = 6;
  bool json_out = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--json")) json_out = true;
  }
  nlohmann::json report;
  lookout::PrintRig({"dissertation rig", 720, 480, 43.0, 8.14, 20.0}, frames, json_out, &report);
  lookout::PrintRig({"modern rig", 1920, 1080, 20.0, 20.0, 25.0}, frames, json_out, &report);
  const std::string data = LOOKOUT_SHARED_DATA_DIR;
  lookout::PrintMiddlebury("middlebury cones", data + "/middlebury2003-cones/cones/im2.png",
                           data + "/middlebury2003-cones/cones/im6.png",
                           data + "/middlebury2003-cones/cones/disp2.pgm", 4.0, 64, json_out,
                           &report);
  lookout::PrintMiddlebury("middlebury aloe", data + "/middlebury-aloe-opencv/aloeL.jpg",
                           data + "/middlebury-aloe-opencv/aloeR.jpg",
                           data + "/middlebury-aloe-opencv/aloeGT.png", 1.0, 240, json_out,
                           &report);
  if (json_out) std::printf("%s\n", report.dump(2).c_str());
  return 0;
}
