#pragma once

// Runs the `lookout` command line as a user does, for the CLI's tests.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace lookout::testing {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline CliRun Lookout(const std::string& args) {
  // Per process and call: ctest runs these tests in parallel processes.
  static int calls = 0;
  const fs::path err_file =
      fs::temp_directory_path() / ("lookout_cli_test_stderr_" + std::to_string(getpid()) + "_" +
                                   std::to_string(++calls) + ".txt");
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
  fs::remove(err_file);
  return run;
}

inline fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lookout_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace lookout::testing
