#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace lookout::cli {

// Options every subcommand shares.
struct GlobalOptions {
  bool json = false;  // print one JSON object instead of text
};

// Prints a command's result: the JSON object with --json, else the text.
void Emit(const GlobalOptions& global, const nlohmann::json& result, const std::string& text);

// A one-line progress bar on stderr ("label [#####     ] 50/100"); silent with --json.
class ProgressBar {
 public:
  ProgressBar(const GlobalOptions& global, std::string label);
  ~ProgressBar();
  void Update(int64_t done, int64_t total);

 private:
  bool enabled_;
  std::string label_;
  int last_permille_ = -1;
};

// Runs an options struct's Check() and names the flag the user typed: a message starting with
// a field name ("settle_s must be ...", "baseline_m: ...") comes back as "--settle-s must be ...".
void CheckNamingFlags(const std::function<void()>& check);

// Each subcommand adds itself to the app; its callback throws lookout::Error on failure.
void AddSimCommand(CLI::App& app, const GlobalOptions& global);
void AddSimCalibrationCommand(CLI::App& app, const GlobalOptions& global);
void AddInfoCommand(CLI::App& app, const GlobalOptions& global);
void AddRigErrorCommand(CLI::App& app, const GlobalOptions& global);
void AddMeasureCommand(CLI::App& app, const GlobalOptions& global);
void AddEvaluateCommand(CLI::App& app, const GlobalOptions& global);
void AddProcessCommand(CLI::App& app, const GlobalOptions& global);
void AddHorizonCommand(CLI::App& app, const GlobalOptions& global);
void AddCalibrateCommand(CLI::App& app, const GlobalOptions& global);
void AddRecordCommand(CLI::App& app, const GlobalOptions& global);
void AddWatchCommand(CLI::App& app, const GlobalOptions& global);
void AddNavCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace lookout::cli
