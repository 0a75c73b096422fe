// The `lookout` command line as a user runs it: real process, real files, exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

CliRun Lookout(const std::string& args) {
  const fs::path err_file = fs::temp_directory_path() / "lookout_cli_test_stderr.txt";
  const std::string command = std::string(LOOKOUT_CLI) + " " + args + " 2>" + err_file.string();
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) run.out.append(buffer, n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream text;
  text << in.rdbuf();
  run.err = text.str();
  return run;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lookout_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Cli, SimThenInfo) {
  const fs::path dir = TempDir("sim");
  std::ofstream(dir / "s.yaml") << "duration_s: 1\nfps: 10\n"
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
  const CliRun run = Lookout("sim " + (dir / "bad.yaml").string() + " -o " + (dir / "rec").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("bad.yaml: rig.baselin_m: unknown key"), std::string::npos) << run.err;
  // With --json the error is the JSON object on stdout.
  const CliRun json = Lookout("sim " + (dir / "bad.yaml").string() + " -o " + (dir / "rec").string() + " --json");
  EXPECT_EQ(json.exit_code, 1);
  EXPECT_NE(nlohmann::json::parse(json.out)["error"].get<std::string>().find("rig.baselin_m"),
            std::string::npos);
}

TEST(Cli, MissingRecordingNamesThePath) {
  const CliRun run = Lookout("info /nonexistent/recording");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("/nonexistent/recording"), std::string::npos) << run.err;
}

TEST(Cli, UnknownSubcommandFails) {
  EXPECT_NE(Lookout("frobnicate").exit_code, 0);
}

}  // namespace
