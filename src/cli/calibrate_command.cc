// lookout calibrate board | stereo-board | points | rig (issue 7; README "Calibration").
#include "cli/calibrate_report.h"
#include "cli/command.h"
#include "core/calib/camera_file.h"
#include "core/calib/point_calibration.h"
#include "core/geometry/rig_io.h"
#include "core/util/check.h"

#include <cstdio>
#include <memory>
#include <sstream>

#include <glob.h>
#include <opencv2/imgcodecs.hpp>

namespace lookout::cli {
namespace {

// Shell-style patterns (quoted so the shell left them) or plain file names, sorted per pattern.
std::vector<std::string> ExpandFiles(const std::vector<std::string>& patterns,
                                     const std::string& flag) {
  std::vector<std::string> files;
  for (const std::string& p : patterns) {
    glob_t g{};
    const int rc = ::glob(p.c_str(), 0, nullptr, &g);
    if (rc != 0) {
      globfree(&g);
      throw Error(flag + " '" + p + "': no file matches");
    }
    for (size_t i = 0; i < g.gl_pathc; ++i) files.push_back(g.gl_pathv[i]);
    globfree(&g);
  }
  return files;
}

struct BoardArgs {
  std::string board = "9x6";
  double square_m = 0.025;
  double reject_view_px = 1.0;
  bool k3 = false;
  BoardSpec Spec() const { return BoardSpec::Parse(board, square_m); }
};

void AddBoardOptions(CLI::App* sub, BoardArgs& a) {
  sub->add_option("--board", a.board,
                  "Chessboard inner corners COLSxROWS (9x6), or charuco:COLSxROWS squares");
  sub->add_option("--square-m", a.square_m, "Side of one board square, m")->required();
  sub->add_option("--reject-view-px", a.reject_view_px,
                  "Reject views whose RMS exceeds this (and 3x the overall RMS)");
  sub->add_flag("--k3", a.k3, "Estimate the sixth-order radial term k3 too (wide lenses)");
}

BoardCalibrationOptions CalibrationOptions(const BoardArgs& a) {
  BoardCalibrationOptions o;
  o.reject_view_px = a.reject_view_px;
  o.estimate_k3 = a.k3;
  CheckNamingFlags([&o] { o.Check(); });
  return o;
}

// Detects the board in every image; all images must have one size.
std::vector<BoardView> DetectAll(const std::vector<std::string>& files, const BoardSpec& board,
                                 cv::Size* size, const GlobalOptions& global,
                                 const std::string& what) {
  std::vector<BoardView> views;
  ProgressBar bar(global, "finding the board (" + what + ")");
  for (size_t i = 0; i < files.size(); ++i) {
    const cv::Mat image = cv::imread(files[i], cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw Error(files[i] + ": cannot read the image (missing, or not an image)");
    if (size->area() == 0) *size = image.size();
    if (image.size() != *size) {
      throw Error(files[i] + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                  " differs from the first image's " + std::to_string(size->width) + "x" +
                  std::to_string(size->height) + ": one camera's images must share one size");
    }
    views.push_back(DetectBoard(image, board, {}, files[i]));
    bar.Update(i + 1, files.size());
  }
  return views;
}

void AddBoard(CLI::App& parent, const GlobalOptions& global) {
  struct Args : BoardArgs {
    std::vector<std::string> images;
    std::string output;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand("board", "Intrinsics of one camera from views of a board");
  sub->add_option("--images", a->images,
                  "Board images (files or quoted patterns such as 'cal/left*.png')")
      ->required();
  AddBoardOptions(sub, *a);
  sub->add_option("-o,--output", a->output, "Camera file to write (YAML)")->required();
  sub->callback([a, &global] {
    const BoardSpec board = a->Spec();
    cv::Size size;
    const std::vector<BoardView> views =
        DetectAll(ExpandFiles(a->images, "--images"), board, &size, global, "camera");
    const BoardCalibration cal = CalibrateBoard(views, board, size, CalibrationOptions(*a));
    CameraFile file;
    file.camera.intrinsics = cal.intrinsics;
    file.camera.distortion = cal.distortion;
    file.method = "board " + board.ToString();
    file.rms_px = cal.rms_px;
    file.observations = cal.views_used;
    SaveCameraFile(file, a->output);
    Emit(global,
         {{"camera", CameraJson(file.camera, false)},
          {"board", BoardViewsJson(cal)},
          {"output", a->output}},
         CameraText("camera (board " + board.ToString() + ")", file.camera, false) +
             BoardViewsText(cal) + "wrote " + a->output + "\n");
  });
}

void AddStereoBoard(CLI::App& parent, const GlobalOptions& global) {
  struct Args : BoardArgs {
    std::vector<std::string> left, right;
    std::string output;
    double height_m = 0.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand(
      "stereo-board", "Both cameras and their relative pose from board views seen by both");
  sub->add_option("--left", a->left, "Left images, in the same order as the right ones")
      ->required();
  sub->add_option("--right", a->right, "Right images")->required();
  AddBoardOptions(sub, *a);
  sub->add_option("--height-m", a->height_m,
                  "Height of the rig above the waterline, m (the board does not know it)");
  sub->add_option("-o,--output", a->output, "Rig file to write (YAML)")->required();
  sub->callback([a, &global] {
    const BoardSpec board = a->Spec();
    const std::vector<std::string> lf = ExpandFiles(a->left, "--left"),
                                   rf = ExpandFiles(a->right, "--right");
    if (lf.size() != rf.size()) {
      throw Error("--left has " + std::to_string(lf.size()) + " images and --right " +
                  std::to_string(rf.size()) +
                  ": give one right image per left image, in the same order");
    }
    cv::Size size;
    const std::vector<BoardView> lv = DetectAll(lf, board, &size, global, "left");
    const std::vector<BoardView> rv = DetectAll(rf, board, &size, global, "right");
    const StereoBoardCalibration cal =
        CalibrateStereoBoard(lv, rv, board, size, CalibrationOptions(*a));
    const StereoRig rig = RigFromStereoBoard(cal, a->height_m, "stereo-board");
    SaveRig(rig, a->output);
    std::ostringstream t;
    t << CameraText("left camera", rig.left, true) << BoardViewsText(cal.left)
      << CameraText("right camera", rig.right, true) << BoardViewsText(cal.right) << "stereo: RMS "
      << cal.rms_px << " px over " << cal.pairs_used << " pairs, baseline " << cal.baseline_m
      << " m\n"
      << "note: the left camera is taken as level and looking ahead; calibrate each camera's pose "
         "from surveyed points (calibrate points) to place the pair on the ship\n"
      << "wrote " << a->output << "\n";
    Emit(global,
         {{"left", CameraJson(rig.left, true)},
          {"right", CameraJson(rig.right, true)},
          {"rms_px", cal.rms_px},
          {"baseline_m", cal.baseline_m},
          {"pairs_used", cal.pairs_used},
          {"output", a->output}},
         t.str());
  });
}

std::string SigmaText(const CameraCalibration& c) {
  char line[240];
  std::snprintf(line, sizeof line,
                "  1-sigma: phi %.5f %.5f %.5f deg, T %.4f %.4f %.4f m, pointing (centre-ray "
                "bearing) %.5f deg\n",
                c.sigma_phi_deg.x(), c.sigma_phi_deg.y(), c.sigma_phi_deg.z(),
                c.sigma_position_m.x(), c.sigma_position_m.y(), c.sigma_position_m.z(),
                c.sigma_center_bearing_deg);
  return line;
}

void AddPoints(CLI::App& parent, const GlobalOptions& global) {
  struct Args {
    std::string points, intrinsics, output;
    int width_px = 0, height_px = 0;
    bool no_distortion = false;
    double outlier_px = 1.5;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand("points",
                                        "One camera from surveyed points (DLT, Eq. 2-15..2-37), or "
                                        "its pose with known intrinsics (PnP)");
  sub->add_option("--points", a->points,
                  "CSV with columns x_m,y_m,z_m,u_px,v_px (ship frame; optional name)")
      ->required();
  sub->add_option("--intrinsics", a->intrinsics,
                  "Camera file from `calibrate board`: keep its K and distortion, solve the pose");
  sub->add_option("--width-px", a->width_px, "Image width (needed without --intrinsics)");
  sub->add_option("--height-px", a->height_px, "Image height (needed without --intrinsics)");
  sub->add_flag("--no-distortion", a->no_distortion, "Do not estimate k1, k2 (Eq. 2-37)");
  sub->add_option("--outlier-px", a->outlier_px,
                  "Flag and leave out points whose residual exceeds this, px (0: keep all)");
  sub->add_option("-o,--output", a->output, "Camera file to write (YAML)")->required();
  sub->callback([a, &global] {
    const std::vector<SurveyedPoint> points = LoadSurveyedPoints(a->points);
    CameraCalibration cal;
    if (!a->intrinsics.empty()) {
      const CameraFile k = LoadCameraFile(a->intrinsics);
      PoseOptions o;
      o.outlier_px = a->outlier_px;
      cal = CalibratePoseFromPoints(points, k.camera.intrinsics, k.camera.distortion, o);
    } else {
      if (a->width_px <= 0 || a->height_px <= 0) {
        throw Error(
            "--width-px and --height-px: the image size is needed when no --intrinsics file is "
            "given");
      }
      PointCalibrationOptions o;
      o.width_px = a->width_px;
      o.height_px = a->height_px;
      o.estimate_distortion = !a->no_distortion;
      o.outlier_px = a->outlier_px;
      cal = CalibrateCameraFromPoints(points, o);
    }
    SaveCameraFile(CameraFileFrom(cal), a->output);
    std::ostringstream t;
    t << CameraText("camera (" + cal.method + ", " + a->points + ")", cal.camera, true)
      << SigmaText(cal) << ResidualsText(cal.residuals, 5) << "wrote " << a->output << "\n";
    Emit(global,
         {{"camera", CameraJson(cal.camera, true)},
          {"method", cal.method},
          {"rms_px", cal.rms_px},
          {"outliers", cal.outliers},
          {"sigma_center_bearing_deg", cal.sigma_center_bearing_deg},
          {"residuals", ResidualsJson(cal.residuals)},
          {"output", a->output}},
         t.str());
  });
}

void AddRig(CLI::App& parent, const GlobalOptions& global) {
  struct Args {
    std::string left, right, output, name = "rig", hull_from;
    double match_error_px = 0.1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand(
      "rig", "Put two calibrated cameras into a rig file, with the range error it implies");
  sub->add_option("--left", a->left, "Left camera file (with its pose: from `calibrate points`)")
      ->required();
  sub->add_option("--right", a->right, "Right camera file")->required();
  sub->add_option("--name", a->name, "Rig name");
  sub->add_option("--hull-points-from", a->hull_from,
                  "Copy the hull points of this rig file (ch. 7.2.2)");
  sub->add_option("--match-error-px", a->match_error_px,
                  "Matching error for the range-error figures, px");
  sub->add_option("-o,--output", a->output, "Rig file to write (YAML)")->required();
  sub->callback([a, &global] {
    const CameraFile l = LoadCameraFile(a->left), r = LoadCameraFile(a->right);
    for (const auto* f : {&l, &r}) {
      if (!f->has_pose) {
        throw Error(
            (f == &l ? a->left : a->right) +
            ": this camera has no calibrated pose (from `calibrate board`?): run `calibrate points "
            "--intrinsics` with surveyed points first");
      }
    }
    const CameraCalibration lc = CalibrationFrom(l), rc = CalibrationFrom(r);
    StereoRig rig = ComposeRig(lc, rc, a->name);
    if (!a->hull_from.empty()) rig.hull_points = LoadRig(a->hull_from).hull_points;
    SaveRig(rig, a->output);
    const RigCalibrationReport report = ReportRig(lc, rc, a->match_error_px);
    Emit(global,
         {{"left", CameraJson(rig.left, true)},
          {"right", CameraJson(rig.right, true)},
          {"report", RigReportJson(report)},
          {"output", a->output}},
         CameraText("left camera (" + a->left + ", RMS " + std::to_string(l.rms_px) + " px)",
                    rig.left, true) +
             CameraText("right camera (" + a->right + ", RMS " + std::to_string(r.rms_px) + " px)",
                        rig.right, true) +
             RigReportText(report) + "wrote " + a->output + "\n");
  });
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* sub =
      app.add_subcommand("calibrate", "Calibrate the cameras: board, stereo-board, points, rig");
  sub->require_subcommand(1);
  AddBoard(*sub, global);
  AddStereoBoard(*sub, global);
  AddPoints(*sub, global);
  AddRig(*sub, global);
}

}  // namespace lookout::cli
