// lookout: the headless command line on lookout_core (docs/ARCHITECTURE.md, README "User guide").
#include "cli/command.h"
#include "core/util/check.h"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"Lookout: stereo-vision lookout assistant for ships (command line)"};
  app.require_subcommand(1);
  app.fallthrough();  // global flags such as --json may follow the subcommand
  app.set_version_flag("--version", "lookout 0.1.0");
  lookout::cli::GlobalOptions global;
  app.add_flag("--json", global.json, "Print one JSON object instead of text");
  lookout::cli::AddSimCommand(app, global);
  lookout::cli::AddSimCalibrationCommand(app, global);
  lookout::cli::AddInfoCommand(app, global);
  lookout::cli::AddRigErrorCommand(app, global);
  lookout::cli::AddMeasureCommand(app, global);
  lookout::cli::AddEvaluateCommand(app, global);
  lookout::cli::AddProcessCommand(app, global);
  lookout::cli::AddHorizonCommand(app, global);
  lookout::cli::AddCalibrateCommand(app, global);
  lookout::cli::AddRecordCommand(app, global);
  lookout::cli::AddWatchCommand(app, global);
  lookout::cli::AddNavCommand(app, global);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    if (global.json) {
      std::cout << nlohmann::json{{"error", e.what()}}.dump(2) << std::endl;
    }
    std::cerr << "lookout: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
