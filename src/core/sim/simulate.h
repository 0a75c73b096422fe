#pragma once

#include "core/sim/scenario.h"

#include <cstdint>
#include <functional>
#include <string>

namespace lookout {

struct SimulateOptions {
  int64_t max_frames = -1;  // render at most this many frames; -1 = the scenario's duration
  int threads = 0;          // render threads; 0 = all hardware threads
};

// Called after each frame with (frames done, frames total); return false to cancel.
using SimulateProgress = std::function<bool(int64_t, int64_t)>;

class StereoSimulator;

// Writes the template PNG of each hull point next to calibration.yaml in `dir` (names from the
// rig's hull points, StereoSimulator::RenderHullTemplates). Throws lookout::Error naming the file.
void WriteHullTemplates(const StereoSimulator& simulator, const std::string& dir);

// Renders `scenario` into a stereo recording at `out_dir` (core/io/recording.h) with
// calibration.yaml, scenario.yaml, truth.jsonl and nav.nmea (sim/nav_stream.h). Returns the number
// of frames written. Throws lookout::Error when the directory cannot be written.
int64_t SimulateRecording(const Scenario& scenario, const std::string& out_dir,
                          const SimulateOptions& options = {},
                          const SimulateProgress& progress = {});

}  // namespace lookout
