// Simulated calibration sessions: the corners and points a calibration will measure in the
// rendered images must lie where the written ground truth says, to a small fraction of a
// pixel, or no calibration error measured against it means anything.
#include "core/sim/calibration_session.h"

#include "core/geometry/rig_io.h"
#include "core/util/check.h"
#include "core/util/resources.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

Scenario DissertationRig() {
  return LoadScenario(ResourcePath("scenarios/calibration/dissertation_rig.yaml"));
}

// Rows of a CSV file as maps from the header's column names; '#' lines are comments.
std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < std::min(cells.size(), header.size()); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double Num(const std::map<std::string, std::string>& row, const std::string& key) {
  return std::stod(row.at(key));
}

// The checks below look at one small rendered session (rendered once: CTest runs each test in
// its own process).
void CheckLayout(const fs::path& dir, const CalibrationSessionSummary& summary) {
  for (const char* file : {"rig_truth.yaml", "session.yaml", "scenario.yaml", "board/board.yaml",
                           "board/corners_truth.csv", "board/left_00.png", "board/right_05.png",
                           "landmarks/left.png", "landmarks/right.png", "landmarks/points_left.csv",
                           "landmarks/points_right.csv", "landmarks/survey.csv"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  EXPECT_EQ(summary.board_images[0], 6);
  EXPECT_EQ(summary.board_images[1], 6);
  const auto corners = ReadCsv(dir / "board/corners_truth.csv");
  EXPECT_EQ(corners.size(), 2u * 6u * 54u);
  EXPECT_EQ(ReadCsv(dir / "landmarks/survey.csv").size(), 30u + 4u);  // and the hull markers
  const cv::Mat image = cv::imread((dir / "board/left_03.png").string());
  EXPECT_EQ(image.cols, 720);
  EXPECT_EQ(image.rows, 480);
}

void CheckBoardCorners(const fs::path& dir) {
  std::map<std::string, std::vector<cv::Point2f>> truth;
  for (const auto& row : ReadCsv(dir / "board/corners_truth.csv")) {
    std::vector<cv::Point2f>& corners = truth[row.at("image")];
    ASSERT_EQ(std::stoi(row.at("index")), static_cast<int>(corners.size()));
    corners.emplace_back(Num(row, "u_px"), Num(row, "v_px"));
  }
  ASSERT_EQ(truth.size(), 12u);
  int found = 0, good = 0;
  double worst_rms = 0.0;
  for (const auto& [file, expected] : truth) {
    cv::Mat gray;
    cv::cvtColor(cv::imread((dir / "board" / file).string()), gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(gray, cv::Size(9, 6), corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      ADD_FAILURE() << file << ": board not found";
      continue;
    }
    ++found;
    cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    ASSERT_EQ(corners.size(), expected.size());
    // The detector may start from either end of the board.
    double forward = 0.0, reversed = 0.0;
    const size_t n = corners.size();
    for (size_t i = 0; i < n; ++i) {
      forward += std::pow(cv::norm(corners[i] - expected[i]), 2);
      reversed += std::pow(cv::norm(corners[n - 1 - i] - expected[i]), 2);
    }
    const double rms = std::sqrt(std::min(forward, reversed) / n);
    std::printf("  %s: corners %.4f px RMS from the truth\n", file.c_str(), rms);
    worst_rms = std::max(worst_rms, rms);
    good += rms < 0.1 ? 1 : 0;
  }
  std::printf("  found %d of %zu boards, worst %.4f px RMS\n", found, truth.size(), worst_rms);
  EXPECT_GE(found, 11);
  EXPECT_GE(good, 11);
}

void CheckLandmarkCentres(const fs::path& dir) {
  int points = 0;
  double worst = 0.0, sum_sq = 0.0;
  for (const char* side : {"left", "right"}) {
    cv::Mat gray;
    cv::cvtColor(cv::imread((dir / "landmarks" / (std::string(side) + ".png")).string()), gray,
                 cv::COLOR_BGR2GRAY);
    const auto rows = ReadCsv(dir / "landmarks" / ("points_" + std::string(side) + ".csv"));
    EXPECT_GE(rows.size(), 20u) << side;
    for (const auto& row : rows) {
      const cv::Point2f truth(Num(row, "u_px"), Num(row, "v_px"));
      // 1.5 px off, in a direction that changes from point to point.
      const double a = 2.399 * points;
      std::vector<cv::Point2f> corner = {truth + cv::Point2f(1.5 * std::cos(a), 1.5 * std::sin(a))};
      cv::cornerSubPix(
          gray, corner, cv::Size(5, 5), cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
      const double error = cv::norm(corner[0] - truth);
      EXPECT_LT(error, 0.1) << side << " " << row.at("name");
      worst = std::max(worst, error);
      sum_sq += error * error;
      ++points;
    }
  }
  std::printf("  %d landmark and hull marker views: %.4f px RMS, worst %.4f px\n", points,
              std::sqrt(sum_sq / points), worst);
}

void CheckSurveyProjection(const fs::path& dir) {
  const StereoRig rig = LoadRig((dir / "rig_truth.yaml").string());
  std::map<std::string, Eigen::Vector3d> survey;
  for (const auto& row : ReadCsv(dir / "landmarks/survey.csv")) {
    survey[row.at("name")] = Eigen::Vector3d(Num(row, "x_m"), Num(row, "y_m"), Num(row, "z_m"));
  }
  double worst = 0.0;
  int checked = 0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Camera camera = rig.camera(side).InShip();
    for (const auto& row :
         ReadCsv(dir / "landmarks" / ("points_" + std::string(SideName(side)) + ".csv"))) {
      ASSERT_EQ(survey.count(row.at("name")), 1u) << row.at("name");
      const Eigen::Vector3d& position = survey[row.at("name")];
      EXPECT_NEAR(position.x(), Num(row, "x_m"), 1e-9);
      const Eigen::Vector2d pixel = *camera.Project(position);
      worst = std::max(worst, (pixel - Eigen::Vector2d(Num(row, "u_px"), Num(row, "v_px"))).norm());
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);
  EXPECT_LT(worst, 1e-6);
  std::printf("  %d points: projected to %.2e px of the written pixels\n", checked, worst);
}

TEST(CalibrationSession, RenderedImagesMatchTheWrittenTruth) {
  const fs::path dir =
      fs::temp_directory_path() / ("lookout_calibration_session_" + std::to_string(getpid()));
  fs::remove_all(dir);
  CalibrationSessionSpec spec;
  spec.views = 6;  // the corners, the middle of the top edge and the centre: fast
  const CalibrationSessionSummary summary =
      RenderCalibrationSession(DissertationRig(), spec, dir.string());
  {
    SCOPED_TRACE("layout");
    CheckLayout(dir, summary);
  }
  {
    SCOPED_TRACE("chessboard corners");
    CheckBoardCorners(dir);
  }
  {
    SCOPED_TRACE("landmark centres");
    CheckLandmarkCentres(dir);
  }
  {
    SCOPED_TRACE("survey projection");
    CheckSurveyProjection(dir);
  }
  fs::remove_all(dir);
}

// The plan alone (no rendering): poses and places as the spec asks.

TEST(CalibrationPlan, BoardViewsCoverTheImageAtVariedPoses) {
  const CalibrationSessionSpec spec;
  const CalibrationSessionPlan plan = PlanCalibrationSession(DissertationRig(), spec);
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(plan.shots[c].size(), 15u);
    cv::Mat1i cells(3, 3, 0);  // corners seen per ninth of the image
    double min_distance = 1e9, max_distance = 0.0, max_tilt_x = 0.0, max_tilt_y = 0.0;
    for (const BoardShot& shot : plan.shots[c]) {
      ASSERT_EQ(shot.corners_px.size(), 54u);
      for (const Eigen::Vector2d& px : shot.corners_px) {
        ASSERT_TRUE(px.x() > 0 && px.y() > 0 && px.x() < 719 && px.y() < 479) << shot.image_file;
        ++cells(static_cast<int>(px.y() / 160), static_cast<int>(px.x() / 240));
      }
      min_distance = std::min(min_distance, shot.distance_m);
      max_distance = std::max(max_distance, shot.distance_m);
      max_tilt_x = std::max(max_tilt_x, std::abs(shot.tilt_x_deg));
      max_tilt_y = std::max(max_tilt_y, std::abs(shot.tilt_y_deg));
    }
    int min_cell = 1 << 30;
    for (int i = 0; i < 9; ++i) min_cell = std::min(min_cell, cells(i / 3, i % 3));
    std::printf(
        "  camera %d: %d to %d corners per ninth of the image, board %.2f to %.2f m away,"
        " tilts up to %.1f and %.1f deg\n",
        c, min_cell, *std::max_element(cells.begin(), cells.end()), min_distance, max_distance,
        max_tilt_x, max_tilt_y);
    EXPECT_GE(min_cell, 20) << "camera " << c << ": a ninth of the image has few corners:\n"
                            << cells;
    EXPECT_GT(min_distance, 1.3);
    EXPECT_LT(max_distance, 4.5);
    EXPECT_GT(max_distance - min_distance, 1.0);
    EXPECT_GT(max_tilt_x, 25.0);
    EXPECT_GT(max_tilt_y, 25.0);
    // Corner 0 upper left, corner cols - 1 to its right, corner cols below it (index order).
    const BoardShot& centre = plan.shots[c][4];
    EXPECT_GT(centre.corners_px[8].x(), centre.corners_px[0].x());
    EXPECT_GT(centre.corners_px[9].y(), centre.corners_px[0].y());
  }
}

TEST(CalibrationPlan, LandmarksSpreadOverRangesAndBothViews) {
  const CalibrationSessionSpec spec;
  const CalibrationSessionPlan plan = PlanCalibrationSession(DissertationRig(), spec);
  ASSERT_EQ(plan.points.size(), 34u);
  double min_range = 1e9, max_range = 0.0, min_height = 1e9, max_height = 0.0;
  int both = 0, smallest_px = 1 << 30;
  double min_u = 1e9, max_u = 0.0;
  for (const SessionPoint& p : plan.points) {
    if (p.hull_marker) {
      EXPECT_TRUE(p.seen[0] && p.seen[1]) << p.name;
      continue;
    }
    EXPECT_TRUE(p.seen[0] || p.seen[1]) << p.name;
    EXPECT_EQ(p.surveyed_m, p.position_ship_m);  // no survey noise by default
    const double range = std::hypot(p.position_ship_m.x(), p.position_ship_m.z());
    min_range = std::min(min_range, range);
    max_range = std::max(max_range, range);
    min_height = std::min(min_height, p.position_ship_m.y());
    max_height = std::max(max_height, p.position_ship_m.y());
    both += p.seen[0] && p.seen[1];
    const int px = static_cast<int>(2.0 * p.board.half_size_m * 914.0 / range);
    smallest_px = std::min(smallest_px, px);
    if (p.seen[0]) {
      min_u = std::min(min_u, p.pixel[0].x());
      max_u = std::max(max_u, p.pixel[0].x());
    }
  }
  EXPECT_LT(min_range, 45.0);
  EXPECT_GT(max_range, 1000.0);
  EXPECT_LT(min_height, 10.0);
  EXPECT_LE(max_height, 40.0);
  EXPECT_GT(max_height, 25.0);
  EXPECT_GE(both, 24);  // most seen by both
  EXPECT_GE(smallest_px, 20);
  EXPECT_LT(min_u, 120.0);  // spread across the left image
  EXPECT_GT(max_u, 600.0);

  CalibrationSessionSpec noisy = spec;
  noisy.survey_noise_m = 0.05;
  const CalibrationSessionPlan with_noise = PlanCalibrationSession(DissertationRig(), noisy);
  double sum_sq = 0.0;
  for (const SessionPoint& p : with_noise.points)
    sum_sq += (p.surveyed_m - p.position_ship_m).squaredNorm();
  EXPECT_NEAR(std::sqrt(sum_sq / (3.0 * with_noise.points.size())), 0.05, 0.02);
}

TEST(CalibrationPlan, BadSpecsNamed) {
  const auto error_of = [](const CalibrationSessionSpec& spec) -> std::string {
    try {
      spec.Check();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  CalibrationSessionSpec spec;
  EXPECT_EQ(error_of(spec), "");
  spec.views = 0;
  EXPECT_EQ(error_of(spec).rfind("views", 0), 0u) << error_of(spec);
  spec = {};
  spec.board.rows = spec.board.cols;
  EXPECT_NE(error_of(spec).find("must differ"), std::string::npos);
  spec = {};
  spec.landmarks = 500;
  EXPECT_EQ(error_of(spec).rfind("landmarks", 0), 0u);
  // Far too many landmarks to spread without overlaps: a message that says what to do.
  spec = {};
  spec.landmarks = 200;
  spec.landmark_span_px = 150.0;
  try {
    PlanCalibrationSession(DissertationRig(), spec);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ask for fewer landmarks"), std::string::npos) << e.what();
  }
}

TEST(CalibrationScenarios, LensModelsAsDeclared) {
  const Scenario dissertation = DissertationRig();
  EXPECT_EQ(dissertation.rig.camera.distortion.model, DistortionModel::kRadialCorrective);
  EXPECT_DOUBLE_EQ(dissertation.rig.camera.distortion.k1, -0.08);
  // A clearly measurable distortion: pixels near the image's edge move by several pixels.
  const Camera camera = ScenarioRig(dissertation).left.InShip();
  const Intrinsics& in = camera.intrinsics();
  const Eigen::Vector2d corner(0.0, 0.0);
  const Eigen::Vector2d n = camera.PixelToNormalized(corner);
  const Eigen::Vector2d pinhole(in.alpha_u * n.x() + in.u0, in.alpha_v * n.y() + in.v0);
  const double shift = (pinhole - corner).norm();
  EXPECT_GT(shift, 4.0);
  EXPECT_LT(shift, 12.0);
  const Scenario modern = LoadScenario(ResourcePath("scenarios/calibration/modern_rig.yaml"));
  EXPECT_EQ(modern.rig.camera.distortion.model, DistortionModel::kOpenCV);
  EXPECT_EQ(modern.rig.camera.width_px, 1920);
  EXPECT_TRUE(PlanCalibrationSession(modern, CalibrationSessionSpec{}).points.size() >= 30u);

  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      ParseScenario(yaml, "c.yaml");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("rig: {camera: {distortion_model: fisheye, k1: 0.1}}\n")
                .find("rig.camera.distortion_model"),
            std::string::npos);
  EXPECT_NE(error_of("rig: {camera: {distortion_model: radial_corrective, k1: 0.1, p1: 0.01}}\n")
                .find("k1 and k2 only"),
            std::string::npos);
}

}  // namespace
}  // namespace lookout
