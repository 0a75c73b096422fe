// Rendering and writing a simulated calibration session (calibration_session.h); the geometry
// is planned in calibration_plan.cc.
#include "core/sim/calibration_session.h"

#include "core/geometry/rig_io.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/sea_sky.h"
#include "core/util/check.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw Error(path.string() + ": cannot write the file");
  out << text;
  if (!out) throw Error(path.string() + ": write failed (disk full?)");
}

void WritePng(const fs::path& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw Error(path.string() + ": cannot write the image: " + e.what());
  }
  if (!written) throw Error(path.string() + ": cannot write the image");
}

// Fixed-point text: 9 decimals keep pixels and metres exact far below what any test asks.
std::string Num(double value) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(9) << value;
  return s.str();
}

// The session's point boards in view of `camera`, far to near (each is drawn over the ones
// before it).
std::vector<PlacedBoard> SceneryBoards(const CalibrationSessionPlan& plan, const Camera& camera) {
  std::vector<const SessionPoint*> points;
  for (const SessionPoint& p : plan.points) points.push_back(&p);
  const Eigen::Vector3d eye = camera.center_world();
  std::stable_sort(
      points.begin(), points.end(), [&eye](const SessionPoint* a, const SessionPoint* b) {
        return (a->board.center_world - eye).norm() > (b->board.center_world - eye).norm();
      });
  std::vector<PlacedBoard> boards;
  for (const SessionPoint* p : points) boards.push_back(p->board);
  return boards;
}

std::string CornersCsv(const CalibrationSessionPlan& plan, const ChessboardPattern& board) {
  std::ostringstream out;
  out << "# Exact pixel of every inner corner of the chessboard in each image (pixel centres at\n"
      << "# integer coordinates, lens distortion included). Object point of corner `index`:\n"
      << "# (col * square_m, row * square_m, 0) with col = index % " << board.cols
      << ", row = index / " << board.cols << ", square_m = " << board.square_m << ";\n"
      << "# col runs along the board's rows of " << board.cols
      << " corners, corner 0 is the upper left one seen from the front.\n"
      << "image,index,u_px,v_px\n";
  for (const std::vector<BoardShot>& shots : plan.shots) {
    for (const BoardShot& shot : shots) {
      for (size_t i = 0; i < shot.corners_px.size(); ++i) {
        out << shot.image_file << "," << i << "," << Num(shot.corners_px[i].x()) << ","
            << Num(shot.corners_px[i].y()) << "\n";
      }
    }
  }
  return out.str();
}

std::string BoardYaml(const ChessboardPattern& board) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);  // 0.09, not 0.089999999999999997
  out << YAML::Comment(
      "Chessboard of the simulated session: cols x rows inner corners, (cols+1) x"
      " (rows+1) squares in a white margin. Object point of corner index i:"
      " (i % cols, i / cols, 0) * square_m.");
  out << YAML::BeginMap;
  out << YAML::Key << "cols" << YAML::Value << board.cols;
  out << YAML::Key << "rows" << YAML::Value << board.rows;
  out << YAML::Key << "square_m" << YAML::Value << board.square_m;
  out << YAML::Key << "margin_m" << YAML::Value << board.margin_m;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string PointsCsv(const CalibrationSessionPlan& plan, int camera) {
  std::ostringstream out;
  out << "# Surveyed points fully in view of the " << SideName(static_cast<Side>(camera))
      << " camera: ship frame (X starboard, Y up, Z ahead, origin on\n"
      << "# the waterline below the rig centre) and the exact pixel of each board's centre.\n"
      << "name,x_m,y_m,z_m,u_px,v_px\n";
  for (const SessionPoint& p : plan.points) {
    if (!p.seen[camera]) continue;
    const Eigen::Vector3d& x = p.position_ship_m;
    out << p.name << "," << Num(x.x()) << "," << Num(x.y()) << "," << Num(x.z()) << ","
        << Num(p.pixel[camera].x()) << "," << Num(p.pixel[camera].y()) << "\n";
  }
  return out.str();
}

std::string SurveyCsv(const CalibrationSessionPlan& plan, double noise_m) {
  std::ostringstream out;
  out << "# Surveyed positions (ship frame: X starboard, Y up, Z ahead, origin on the waterline\n"
      << "# below the rig centre) of the landmark boards' and hull markers' centres";
  if (noise_m > 0.0) out << ", with survey errors of " << noise_m << " m s.d. per axis";
  out << ".\nname,x_m,y_m,z_m\n";
  for (const SessionPoint& p : plan.points) {
    out << p.name << "," << Num(p.surveyed_m.x()) << "," << Num(p.surveyed_m.y()) << ","
        << Num(p.surveyed_m.z()) << "\n";
  }
  return out.str();
}

std::string SessionYaml(const Scenario& scenario, const CalibrationSessionSpec& spec,
                        const CalibrationSessionPlan& plan, const CalibrationSessionSummary& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::Comment(
      "Lookout simulated calibration session: what is where. Ground truth:"
      " rig_truth.yaml, board/corners_truth.csv, landmarks/points_*.csv.");
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << 1;
  out << YAML::Key << "scenario" << YAML::Value << scenario.source_file;
  out << YAML::Key << "seed" << YAML::Value << spec.seed;
  const Intrinsics& in = plan.rig.left.intrinsics;
  out << YAML::Key << "image" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "width_px" << YAML::Value << in.width_px << YAML::Key << "height_px" << YAML::Value
      << in.height_px << YAML::EndMap;
  out << YAML::Key << "board" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "spec" << YAML::Value << "board/board.yaml";
  out << YAML::Key << "corners_truth" << YAML::Value << "board/corners_truth.csv";
  out << YAML::Key << "views_per_camera" << YAML::Value << spec.views;
  out << YAML::Key << "board_share" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << spec.min_board_share << spec.max_board_share << YAML::EndSeq;
  out << YAML::Key << "max_tilt_deg" << YAML::Value << spec.max_tilt_deg;
  out << YAML::Key << "max_turn_deg" << YAML::Value << spec.max_turn_deg;
  for (int c = 0; c < 2; ++c) {
    out << YAML::Key << SideName(static_cast<Side>(c)) << YAML::Value << YAML::BeginSeq;
    for (const BoardShot& shot : plan.shots[c]) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "image" << YAML::Value
          << "board/" + shot.image_file << YAML::Key << "distance_m" << YAML::Value
          << shot.distance_m << YAML::Key << "tilt_x_deg" << YAML::Value << shot.tilt_x_deg
          << YAML::Key << "tilt_y_deg" << YAML::Value << shot.tilt_y_deg << YAML::Key << "turn_deg"
          << YAML::Value << shot.turn_deg << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "landmarks" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "count" << YAML::Value << spec.landmarks;
  out << YAML::Key << "hull_markers" << YAML::Value << scenario.rig.hull_markers.size();
  out << YAML::Key << "range_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << spec.min_landmark_range_m << spec.max_landmark_range_m << YAML::EndSeq;
  out << YAML::Key << "max_height_m" << YAML::Value << spec.max_landmark_height_m;
  out << YAML::Key << "span_px" << YAML::Value << spec.landmark_span_px;
  out << YAML::Key << "survey_noise_m" << YAML::Value << spec.survey_noise_m;
  out << YAML::Key << "survey" << YAML::Value << "landmarks/survey.csv";
  for (int c = 0; c < 2; ++c) {
    const std::string side = SideName(static_cast<Side>(c));
    out << YAML::Key << side << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "image" << YAML::Value << "landmarks/" + side + ".png";
    out << YAML::Key << "points" << YAML::Value << "landmarks/points_" + side + ".csv";
    out << YAML::Key << "landmarks_seen" << YAML::Value << s.landmarks_seen[c];
    out << YAML::Key << "hull_markers_seen" << YAML::Value << s.hull_markers_seen[c];
    out << YAML::EndMap;
  }
  out << YAML::Key << "seen_by_both" << YAML::Value << s.landmarks_seen_by_both;
  out << YAML::EndMap;
  out << YAML::Key << "files" << YAML::Value << YAML::Flow << s.files;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

CalibrationSessionSummary RenderCalibrationSession(const Scenario& scenario,
                                                   const CalibrationSessionSpec& spec,
                                                   const std::string& out_dir,
                                                   const CalibrationProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const CalibrationSessionPlan plan = PlanCalibrationSession(scenario, spec);
  const fs::path root(out_dir);
  for (const fs::path& dir : {root, root / "board", root / "landmarks"}) {
    std::error_code error;
    fs::create_directories(dir, error);
    if (error) throw Error(dir.string() + ": cannot create the folder: " + error.message());
  }
  CalibrationSessionSummary summary;
  summary.corners_per_image = spec.board.cols * spec.board.rows;
  const auto write = [&](const std::string& relative, const std::string& text) {
    WriteText(root / relative, text);
    summary.files.push_back(relative);
  };

  // The truth is the geometry; the hull points' templates belong to recordings.
  StereoRig truth = plan.rig;
  for (HullPoint& p : truth.hull_points) p.left.template_file = p.right.template_file = "";
  write("rig_truth.yaml", RigToYaml(truth));
  write("scenario.yaml", scenario.yaml_text);

  const SceneModel scene(scenario);
  std::vector<VesselPose> poses;
  for (size_t i = 0; i < scene.vessels().size(); ++i) poses.push_back(scene.VesselAt(i, 0.0));
  const int64_t total = 2 * (spec.views + 1);
  int64_t done = 0;
  const Attitude level;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int c = static_cast<int>(side);
    const ViewRenderer renderer(plan.rig.camera(side), scenario.supersampling);
    const Camera camera = plan.rig.camera(side).InWorld(level);
    const Eigen::Vector3f gain = SensorGain(scenario, side);
    const std::vector<PlacedBoard> scenery = SceneryBoards(plan, camera);
    RenderScratch scratch;
    // Image 0 is the landmark scene, 1.. the board views: each its own glitter and noise.
    const auto render = [&](int image, const std::vector<PlacedBoard>& boards) {
      const SeaSkyShader shader(scenario.environment, scenario.seed, image, c, 0.0);
      const uint64_t noise_seed = (uint64_t(scenario.seed) << 32) ^ (uint64_t(image) << 1) ^ c;
      return renderer
          .Render(scene, poses, camera, shader, gain, scenario.rig.camera.blur_px,
                  scenario.environment.noise_sigma, noise_seed, boards, &scratch)
          .image;
    };
    for (const BoardShot& shot : plan.shots[c]) {
      std::vector<PlacedBoard> boards = scenery;
      boards.push_back(shot.board);  // held in front of everything
      const std::string relative = "board/" + shot.image_file;
      WritePng(root / relative, render(1 + static_cast<int>(&shot - plan.shots[c].data()), boards));
      summary.files.push_back(relative);
      ++summary.board_images[c];
      if (progress) progress(++done, total);
    }
    const std::string relative = std::string("landmarks/") + SideName(side) + ".png";
    WritePng(root / relative, render(0, scenery));
    summary.files.push_back(relative);
    if (progress) progress(++done, total);
  }

  for (const SessionPoint& p : plan.points) {
    for (int c = 0; c < 2; ++c) {
      if (!p.seen[c]) continue;
      ++(p.hull_marker ? summary.hull_markers_seen : summary.landmarks_seen)[c];
    }
    if (!p.hull_marker && p.seen[0] && p.seen[1]) ++summary.landmarks_seen_by_both;
  }
  write("board/board.yaml", BoardYaml(spec.board));
  write("board/corners_truth.csv", CornersCsv(plan, spec.board));
  write("landmarks/points_left.csv", PointsCsv(plan, 0));
  write("landmarks/points_right.csv", PointsCsv(plan, 1));
  write("landmarks/survey.csv", SurveyCsv(plan, spec.survey_noise_m));
  summary.files.push_back("session.yaml");
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteText(root / "session.yaml", SessionYaml(scenario, spec, plan, summary));
  return summary;
}

}  // namespace lookout
