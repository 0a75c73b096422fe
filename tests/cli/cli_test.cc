// The `lookout` command line as a user runs it: real process, real files, exit codes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using lookout::testing::CliRun;
using lookout::testing::Lookout;
using lookout::testing::TempDir;

TEST(Cli, SimThenInfo) {
  const fs::path dir = TempDir("sim");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 1\nfps: 10\n"
         "rig: {camera: {width_px: 160, height_px: 120, hfov_deg: 30}}\n"
         "targets: [{name: a, start: {x_m: 10, z_m: 700}, course_deg: 90, speed_kn: 8}]\n";
  const CliRun sim = Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string() +
                             " --frames 3 --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const nlohmann::json result = nlohmann::json::parse(sim.out);
  EXPECT_EQ(result["frames"], 3);
  std::ifstream truth(dir / "rec" / "truth.jsonl");
  int lines = 0;
  for (std::string line; std::getline(truth, line);) {
    EXPECT_EQ(nlohmann::json::parse(line)["frame"], lines);
    ++lines;
  }
  EXPECT_EQ(lines, 3);

  const CliRun info = Lookout("info " + (dir / "rec").string() + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json described = nlohmann::json::parse(info.out);
  EXPECT_EQ(described["frames"], 3);
  EXPECT_EQ(described["width_px"], 160);
  EXPECT_NEAR(described["baseline_m"].get<double>(), 8.14, 1e-9);
  EXPECT_TRUE(described["has_truth"].get<bool>());

  const CliRun text = Lookout("info " + (dir / "rec").string());
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("3 stereo pairs"), std::string::npos) << text.out;
}

TEST(Cli, BadScenarioNamesTheKeyAndFails) {
  const fs::path dir = TempDir("bad");
  std::ofstream(dir / "bad.yaml") << "rig: {baselin_m: 3}\n";
  const CliRun run =
      Lookout("sim " + (dir / "bad.yaml").string() + " -o " + (dir / "rec").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("bad.yaml: rig.baselin_m: unknown key"), std::string::npos) << run.err;
  // With --json the error is the JSON object on stdout.
  const CliRun json =
      Lookout("sim " + (dir / "bad.yaml").string() + " -o " + (dir / "rec").string() + " --json");
  EXPECT_EQ(json.exit_code, 1);
  EXPECT_NE(nlohmann::json::parse(json.out)["error"].get<std::string>().find("rig.baselin_m"),
            std::string::npos);
}

TEST(Cli, SimCalibrationWritesASession) {
  const fs::path dir = TempDir("sim_calibration");
  std::ofstream(dir / "s.yaml") << "rig: {camera: {width_px: 320, height_px: 240, hfov_deg: 43,"
                                   " distortion_model: radial_corrective, k1: -0.08, k2: 0.02}}\n";
  const std::string args = "sim-calibration " + (dir / "s.yaml").string() + " -o " +
                           (dir / "session").string() + " --landmarks 6";
  const CliRun run = Lookout(args + " --views 2 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["board_images"], nlohmann::json::array({2, 2}));
  EXPECT_EQ(result["corners_per_image"], 54);
  EXPECT_GE(result["landmarks_seen"]["left"].get<int>(), 4);
  EXPECT_TRUE(fs::exists(dir / "session" / "board" / "right_01.png"));
  EXPECT_TRUE(fs::exists(dir / "session" / "landmarks" / "points_left.csv"));
  const CliRun bad = Lookout(args + " --views 0");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--views must be"), std::string::npos) << bad.err;
}

TEST(Cli, MissingRecordingNamesThePath) {
  const CliRun run = Lookout("info /nonexistent/recording");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("/nonexistent/recording"), std::string::npos) << run.err;
}

TEST(Cli, UnknownSubcommandFails) { EXPECT_NE(Lookout("frobnicate").exit_code, 0); }

// A tiny recording and a tracks file built from its truth with known errors: 30 m to
// starboard, range 2 % long, course 3 deg off once tracking (from frame 5), and a second track
// on open water.
TEST(Cli, EvaluateScoresHandcraftedTracks) {
  const fs::path dir = TempDir("evaluate");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 2\nfps: 10\nrig: {camera: {width_px: 160, height_px: 120, hfov_deg: 30}}\n"
         "own_ship: {speed_kn: 10}\n"
         "targets: [{name: crosser, length_m: 120, start: {x_m: 300, z_m: 2000}, course_deg: 270,"
         " speed_kn: 10}]\n";
  const CliRun sim =
      Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string() + " --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  std::ifstream truth(dir / "rec" / "truth.jsonl");
  std::ofstream tracks(dir / "tracks.csv");
  tracks << "frame,time_s,id,state,range_m,bearing_deg,x_m,z_m,course_deg,speed_kn,cpa_m,tcpa_s,"
            "length_m,confidence\n";
  for (std::string line; std::getline(truth, line);) {
    const nlohmann::json frame = nlohmann::json::parse(line);
    const nlohmann::json& t = frame["targets"][0];
    const int f = frame["frame"];
    const bool tracking = f >= 5;
    char row[256];
    std::snprintf(row, sizeof(row), "%d,%.4f,3,%s,%.3f,0,%.3f,%.3f,%s,10,,,120,0.9\n", f,
                  frame["time_s"].get<double>(), tracking ? "tracking" : "acquiring",
                  t["range_m"].get<double>() * 1.02, t["position_m"][0].get<double>() + 30.0,
                  t["position_m"][2].get<double>(), tracking ? "273" : "");
    tracks << row;
    std::snprintf(row, sizeof(row), "%d,%.4f,9,tracking,600,0,0,600,0,0,,,,0.5\n", f,
                  frame["time_s"].get<double>());
    tracks << row;
  }
  tracks.close();

  const std::string args =
      "evaluate " + (dir / "rec").string() + " " + (dir / "tracks.csv").string();
  const CliRun json = Lookout(args + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json e = nlohmann::json::parse(json.out);
  ASSERT_EQ(e["targets"].size(), 1u);
  const nlohmann::json& crosser = e["targets"][0];
  EXPECT_EQ(crosser["name"], "crosser");
  EXPECT_NEAR(crosser["time_to_track_s"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(crosser["all"]["frames"], 15);
  EXPECT_NEAR(crosser["tracked_s"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(crosser["all"]["position_rmse_m"].get<double>(), 30.0, 1e-3);
  EXPECT_NEAR(crosser["all"]["range_error_rms_percent"].get<double>(), 2.0, 1e-3);
  EXPECT_NEAR(crosser["all"]["course_error_rms_deg"].get<double>(), 3.0, 1e-9);
  EXPECT_TRUE(crosser["settled"]["course_error_rms_deg"].is_null());  // 2 s < 60 s
  EXPECT_EQ(e["false_track_ids"], nlohmann::json::array({9}));
  EXPECT_NEAR(e["false_tracks_per_min"].get<double>(), 30.0, 1e-6);  // one in 2 s
  EXPECT_EQ(e["id_switches"], 0);
  EXPECT_EQ(e["missed_targets"], 0);

  const CliRun text = Lookout(args + " --settle-s 1");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* expected : {"crosser", "30.0", "2.00", "3.00", "false tracks per minute"}) {
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << " in\n" << text.out;
  }

  const CliRun bad = Lookout(args + " --settle-s -1");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--settle-s"), std::string::npos) << bad.err;
  fs::remove(dir / "rec" / "truth.jsonl");
  const CliRun no_truth = Lookout(args);
  EXPECT_EQ(no_truth.exit_code, 1);
  EXPECT_NE(no_truth.err.find("no ground truth"), std::string::npos) << no_truth.err;
}

// The dissertation's rig (ch. 4.2, 4.4): 8.14 m, 43°, 720 px, δ = 0.1 px. Hand-computed from
// Eq. (4-8) ε = 2 · 0.1 / 720 · tan 21.5° = 1.094195766e-4 and Eq. (4-7) on the axis,
// ΔZ = εZ² / (L_B - εZ):
//   1000 m: 109.4195766 / (8.14 - 0.1094195766) = 13.62536 m, 1.362536 %
//   2000 m: 437.6783063 / (8.14 - 0.2188391531) = 55.25431 m, 2.762716 %
//   1 % at 0.01 · 8.14 / (ε · 1.01) = 736.560 m; 5 % at 0.05 · 8.14 / (ε · 1.05) = 3542.50 m.
constexpr const char* kDissertationRig =
    "rig-error --baseline-m 8.14 --hfov-deg 43 --width-px 720 --match-error-px 0.1";

TEST(Cli, RigErrorJsonForTheDissertationsRig) {
  const CliRun run = Lookout(std::string(kDissertationRig) + " --range-m 1000 2000 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(result["baseline_m"].get<double>(), 8.14);
  EXPECT_DOUBLE_EQ(result["hfov_deg"].get<double>(), 43.0);
  EXPECT_EQ(result["width_px"], 720);
  EXPECT_DOUBLE_EQ(result["match_error_px"].get<double>(), 0.1);
  ASSERT_EQ(result["ranges"].size(), 2u);
  EXPECT_DOUBLE_EQ(result["ranges"][0]["range_m"].get<double>(), 1000.0);
  EXPECT_NEAR(result["ranges"][0]["error_m"].get<double>(), 13.62536, 1e-5);
  EXPECT_NEAR(result["ranges"][0]["error_percent"].get<double>(), 1.362536, 1e-6);
  EXPECT_DOUBLE_EQ(result["ranges"][1]["range_m"].get<double>(), 2000.0);
  EXPECT_NEAR(result["ranges"][1]["error_m"].get<double>(), 55.25431, 1e-5);
  EXPECT_NEAR(result["ranges"][1]["error_percent"].get<double>(), 2.762716, 1e-6);
  EXPECT_NEAR(result["range_at_1_percent_m"].get<double>(), 736.560, 1e-3);
  EXPECT_NEAR(result["range_at_5_percent_m"].get<double>(), 3542.50, 1e-2);
}

TEST(Cli, RigErrorTextUsesTheDefaultRanges) {
  const CliRun run = Lookout(kDissertationRig);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* expected :
       {"1852", "3704", "5000", "+13.625", "+55.254", "736.6 m", "3542.5 m"}) {
    EXPECT_NE(run.out.find(expected), std::string::npos) << expected << " in\n" << run.out;
  }
  const CliRun json = Lookout(std::string(kDissertationRig) + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["ranges"].size(), 8u);
}

TEST(Cli, RigErrorBadValuesNameTheOption) {
  const CliRun run =
      Lookout("rig-error --baseline-m -8.14 --hfov-deg 43 --width-px 720 --match-error-px 0.1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--baseline-m"), std::string::npos) << run.err;
  const CliRun zero =
      Lookout("rig-error --baseline-m 8.14 --hfov-deg 43 --width-px 720 --match-error-px 0");
  EXPECT_NE(zero.exit_code, 0);
  EXPECT_NE(zero.err.find("--match-error-px"), std::string::npos) << zero.err;
  const CliRun range = Lookout(std::string(kDissertationRig) + " --range-m 1000 -5");
  EXPECT_NE(range.exit_code, 0);
  EXPECT_NE(range.err.find("--range-m"), std::string::npos) << range.err;
}

}  // namespace

namespace {

// Render a short encounter, track it, score it: one ship, found and ranged.
TEST(Cli, ProcessTracksASimulatedShip) {
  const fs::path dir = TempDir("process");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 4\nfps: 10\nrig: {camera: {width_px: 480, height_px: 320, hfov_deg: 30}}\n"
         "own_ship: {speed_kn: 8}\n"
         "targets: [{name: crosser, type: cargo, length_m: 100, start: {x_m: -100, z_m: 900},"
         " course_deg: 90, speed_kn: 12}]\n";
  ASSERT_EQ(Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string()).exit_code,
            0);
  const CliRun run =
      Lookout("process " + (dir / "rec").string() + " -o " + (dir / "tracks.csv").string() +
              " --motion-csv " + (dir / "motion.csv").string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["frames"], 40);
  // The attitude came from the sea-sky line in every frame; one motion row per frame.
  EXPECT_EQ(result["attitude_sources"]["horizon"], 40) << run.out;
  std::ifstream motion(dir / "motion.csv");
  std::string line;
  int motion_rows = -1;  // the header
  while (std::getline(motion, line)) {
    if (motion_rows >= 0) {
      EXPECT_NE(line.find(",horizon,"), std::string::npos) << line;
    }
    ++motion_rows;
  }
  EXPECT_EQ(motion_rows, 40);
  ASSERT_EQ(result["targets"].size(), 1u) << run.out;
  const nlohmann::json& target = result["targets"][0];
  EXPECT_EQ(target["state"], "tracking");
  // At 4 s the ship is at (-75, 900): range 903 m.
  EXPECT_NEAR(target["range_m"].get<double>(), 903.0, 0.05 * 903.0);

  const CliRun scored = Lookout("evaluate " + (dir / "rec").string() + " " +
                                (dir / "tracks.csv").string() + " --json");
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json score = nlohmann::json::parse(scored.out);
  EXPECT_EQ(score["missed_targets"], 0);
  EXPECT_EQ(score["false_tracks"], 0);
  EXPECT_LE(score["targets"][0]["time_to_track_s"].get<double>(), 3.0);
}

TEST(Cli, ProcessBadOptionsNamesTheKey) {
  const fs::path dir = TempDir("process_bad");
  std::ofstream(dir / "o.yaml") << "tracking:\n  confirm_hits: 0\n";
  std::ofstream(dir / "s.yaml")
      << "duration_s: 0.2\nfps: 10\nrig: {camera: {width_px: 160, height_px: 120}}\n";
  ASSERT_EQ(Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string()).exit_code,
            0);
  const CliRun run = Lookout("process " + (dir / "rec").string() + " -o " +
                             (dir / "t.csv").string() + " --options " + (dir / "o.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("o.yaml:2: tracking.confirm_hits must be in [1, 100], got 0"),
            std::string::npos)
      << run.err;
}

}  // namespace

// `lookout horizon` on a small simulated recording: the CSV's lines against the truth, roll and
// pitch filled in (a recording has a calibration); then a plain image without them, and a
// missing input named in the error.
TEST(Cli, HorizonOfARecordingAndAnImage) {
  const fs::path dir = TempDir("horizon");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 1\nfps: 10\n"
         "rig: {camera: {width_px: 360, height_px: 240, hfov_deg: 43}}\n"
         "own_ship: {roll: {amplitude_deg: 6, period_s: 8, phase_deg: 90}}\n"
         "environment: {sun: {elevation_deg: 30, azimuth_deg: 60}}\n";
  const CliRun sim = Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string() +
                             " --frames 3 --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const CliRun run =
      Lookout("horizon " + (dir / "rec").string() + " -o " + (dir / "h.csv").string() +
              " --overlay " + (dir / "overlay.mp4").string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["found"], 3);
  EXPECT_GT(fs::file_size(dir / "overlay.mp4"), 0u);
  std::ifstream csv(dir / "h.csv"), truth(dir / "rec" / "truth.jsonl");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,found,theta_deg,v_px,roll_deg,pitch_deg,confidence");
  int rows = 0;
  for (std::string truth_line; std::getline(csv, line) && std::getline(truth, truth_line); ++rows) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 7u) << line;
    EXPECT_EQ(f[1], "1") << line;
    const nlohmann::json left = nlohmann::json::parse(truth_line)["cameras"]["left"];
    EXPECT_NEAR(std::stod(f[2]), left["horizon"]["theta_deg"].get<double>(), 0.1) << line;
    EXPECT_NEAR(std::stod(f[3]), left["horizon"]["v_px"].get<double>(), 0.5) << line;
    EXPECT_NEAR(std::stod(f[4]), left["roll_deg"].get<double>(), 0.3) << line;
    EXPECT_FALSE(f[5].empty()) << line;
  }
  EXPECT_EQ(rows, 3);

  // The left video alone: no calibration, so no roll or pitch.
  const CliRun still = Lookout("horizon " + (dir / "rec" / "left.mkv").string() + " -o " +
                               (dir / "v.csv").string() + " --json");
  ASSERT_EQ(still.exit_code, 0) << still.err;
  std::ifstream video_csv(dir / "v.csv");
  std::getline(video_csv, line);
  std::getline(video_csv, line);
  EXPECT_EQ(line.substr(0, 4), "0,1,") << line;
  EXPECT_NE(line.find(",,,"), std::string::npos) << "roll and pitch should be empty: " << line;

  const CliRun missing = Lookout("horizon /nonexistent/sea.mp4 -o " + (dir / "x.csv").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/sea.mp4"), std::string::npos) << missing.err;
}

// calibrate board, then points with the board's K, then rig: the commands chain through their
// files, and their figures come back in --json.
TEST(Cli, CalibrateBoardOnOpenCVsSamples) {
  const fs::path data = fs::path(LOOKOUT_SHARED_DATA_DIR) / "opencv-stereo-chessboard";
  if (!fs::is_directory(data)) GTEST_SKIP() << data << " not found";
  const fs::path dir = TempDir("calibrate_board");
  const CliRun run = Lookout("--json calibrate board --images '" + (data / "left0*.jpg").string() +
                             "' --board 9x6 --square-m 0.025 -o " + (dir / "left.yaml").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_LT(r["board"]["rms_px"].get<double>(), 0.45);
  EXPECT_EQ(r["board"]["views_used"].get<int>(), 9);
  EXPECT_NEAR(r["camera"]["alpha_u"].get<double>(), 536, 0.015 * 536);
  EXPECT_TRUE(fs::exists(dir / "left.yaml"));
  const CliRun wrong = Lookout("calibrate board --images '" + (data / "left0*.jpg").string() +
                               "' --board 7x7 --square-m 0.025 -o " + (dir / "x.yaml").string());
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("not found in any of the 9 images"), std::string::npos) << wrong.err;
  const CliRun none =
      Lookout("calibrate board --images '/nonexistent/*.png' --square-m 0.025 -o x.yaml");
  EXPECT_NE(none.err.find("--images '/nonexistent/*.png': no file matches"), std::string::npos)
      << none.err;
}

TEST(Cli, CalibratePointsThenRig) {
  const fs::path dir = TempDir("calibrate_points");
  // Two cameras 8 m apart looking ahead (K known), 12 surveyed points each, exact pixels.
  const double f = 900, u0 = 359.5, v0 = 239.5;
  for (const char* side : {"left", "right"}) {
    const double cx = std::string(side) == "left" ? -4.0 : 4.0;
    {
      std::ofstream csv(dir / (std::string(side) + ".csv"));
      csv.precision(12);
      csv << "name,x_m,y_m,z_m,u_px,v_px\n";
      for (int i = 0; i < 12; ++i) {
        const double x = -30 + 6.0 * i, y = 5 + 3.0 * (i % 4), z = 60 + 25.0 * (i % 5);
        // Camera at (cx, 20, 0), level: camera x = X - cx, y = -(Y - 20), z = Z.
        csv << "P" << i << "," << x << "," << y << "," << z << "," << u0 + f * (x - cx) / z << ","
            << v0 - f * (y - 20) / z << "\n";
      }
    }
    std::ofstream(dir / "k.yaml") << "format_version: 1\ncamera: {width_px: 720, height_px: 480, "
                                     "alpha_u: 900, alpha_v: 900, u0: 359.5, v0: 239.5, "
                                     "position_ship_m: [0, 0, 0]}\n";
    const CliRun run =
        Lookout("calibrate points --points " + (dir / (std::string(side) + ".csv")).string() +
                " --intrinsics " + (dir / "k.yaml").string() + " -o " +
                (dir / (std::string(side) + ".yaml")).string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("reprojection RMS 0.000 px over 12 points"), std::string::npos)
        << run.out;
  }
  const CliRun rig =
      Lookout("--json calibrate rig --left " + (dir / "left.yaml").string() + " --right " +
              (dir / "right.yaml").string() + " -o " + (dir / "rig.yaml").string());
  ASSERT_EQ(rig.exit_code, 0) << rig.err;
  const nlohmann::json r = nlohmann::json::parse(rig.out);
  EXPECT_NEAR(r["report"]["baseline_m"].get<double>(), 8.0, 1e-6);
  EXPECT_NEAR(r["left"]["position_ship_m"][1].get<double>(), 20.0, 1e-6);
  EXPECT_TRUE(fs::exists(dir / "rig.yaml"));
  // Five points cannot make a DLT, and the message says what to do.
  std::ofstream(dir / "few.csv")
      << "x_m,y_m,z_m,u_px,v_px\n1,2,30,1,1\n2,3,40,2,2\n3,1,50,3,3\n4,5,60,4,4\n5,2,70,5,5\n";
  const CliRun few = Lookout("calibrate points --points " + (dir / "few.csv").string() +
                             " --width-px 720 --height-px 480 -o " + (dir / "x.yaml").string());
  EXPECT_EQ(few.exit_code, 1);
  EXPECT_NE(few.err.find("5 points, at least 6 are needed"), std::string::npos) << few.err;
  const CliRun no_size =
      Lookout("calibrate points --points " + (dir / "few.csv").string() + " -o x.yaml");
  EXPECT_NE(no_size.err.find("--width-px and --height-px"), std::string::npos) << no_size.err;
}

// Live cameras without a camera: the two videos of a simulated recording played as cameras
// (file:), recorded and watched as a user would, with a stationary ship at a known range.
TEST(Cli, RecordAndWatchTwoFileCameras) {
  const fs::path dir = TempDir("live");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 8\nfps: 10\nrig: {camera: {width_px: 480, height_px: 320, hfov_deg: 30}}\n"
         "own_ship: {speed_kn: 0}\n"
         "targets: [{name: anchored, type: cargo, length_m: 100, start: {x_m: -60, z_m: 800},"
         " course_deg: 90, speed_kn: 0}]\n";
  ASSERT_EQ(Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string()).exit_code,
            0);
  const std::string cameras = "file:" + (dir / "rec" / "left.mkv").string() +
                              " file:" + (dir / "rec" / "right.mkv").string();

  const CliRun recorded =
      Lookout("record " + cameras + " -o " + (dir / "live").string() + " --duration-s 3 --rig " +
              (dir / "rec" / "calibration.yaml").string() + " --json");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  const nlohmann::json record = nlohmann::json::parse(recorded.out);
  EXPECT_NEAR(record["frames_written"].get<double>(), 30.0, 8.0) << recorded.out;
  EXPECT_EQ(record["frames_dropped"], 0);
  EXPECT_NEAR(record["fps"].get<double>(), 10.0, 0.5);
  EXPECT_NEAR(record["offset_ms"].get<double>(), 0.0, 20.0);
  const CliRun info = Lookout("info " + (dir / "live").string() + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json described = nlohmann::json::parse(info.out);
  EXPECT_EQ(described["frames"], record["frames_written"]);
  EXPECT_EQ(described["video_codec"], "h264");
  EXPECT_EQ(described["width_px"], 480);

  const CliRun watched =
      Lookout("watch " + cameras + " --rig " + (dir / "rec" / "calibration.yaml").string() +
              " --duration-s 5 --attitude level -o " + (dir / "tracks.csv").string() +
              " --alerts " + (dir / "alerts.csv").string() + " --json");
  ASSERT_EQ(watched.exit_code, 0) << watched.err;
  const nlohmann::json watch = nlohmann::json::parse(watched.out);
  // The alert log is there with its header, a row per change the watch counted.
  std::ifstream alert_log(dir / "alerts.csv");
  std::string line;
  std::getline(alert_log, line);
  EXPECT_EQ(line, "time_s,alert_id,instance,priority,category,state,cause,text");
  int raised_rows = 0;
  while (std::getline(alert_log, line)) raised_rows += line.find(",raised,") != std::string::npos;
  EXPECT_EQ(watch["alerts_raised"].get<int>(), raised_rows) << watched.out;
  // How many of the 50 frames get processed depends on the machine's speed and load (the
  // newest frame is taken); any run must process some.
  EXPECT_GE(watch["frames"].get<int>(), 10) << watched.out;
  EXPECT_EQ(watch["failed_frames"], 0) << watched.out;
  ASSERT_GE(watch["targets"].size(), 1u) << watched.out;
  // The ship is at (-60, 800): range 802 m.
  bool found = false;
  for (const nlohmann::json& target : watch["targets"]) {
    if (target["state"] == "tracking") {
      EXPECT_NEAR(target["range_m"].get<double>(), 802.0, 0.05 * 802.0) << watched.out;
      found = true;
    }
  }
  EXPECT_TRUE(found) << watched.out;
}

TEST(Cli, RecordNamesAMissingCamera) {
  const fs::path dir = TempDir("live_missing");
  const CliRun run = Lookout("record v4l2:///dev/video98 v4l2:///dev/video99 -o " +
                             (dir / "rec").string() + " --connect-timeout-s 1.5");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("/dev/video98"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("no such device"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "rec" / "left.mkv"));
}
