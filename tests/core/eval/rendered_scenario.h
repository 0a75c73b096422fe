#pragma once

// A scenario rendered in memory as a recording would hold it, for the goal tests: the frames,
// the truth as truth.jsonl gives it back, and the navigation stream as nav.nmea gives it back
// (written to a temporary folder and read, so the readers the CLI uses are the ones tested).

#include "core/io/nav_log.h"
#include "core/io/truth_file.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/nav_stream.h"
#include "core/sim/scenario.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace lookout::testing {

struct RenderedScenario {
  std::vector<StereoFrame> frames;
  std::vector<std::string> truth_json;  // each frame's truth line
  std::vector<TruthFrame> truth;
  std::vector<Attitude> attitudes;
  NavLog nav;  // empty unless asked for
};

inline RenderedScenario RenderScenario(const StereoSimulator& simulator, double duration_s,
                                       const std::string& tag, bool with_nav) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("lookout_" + tag + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string truth_path = (dir / "truth.jsonl").string();
  const std::string nav_path = (dir / "nav.nmea").string();
  RenderedScenario out;
  {
    std::ofstream truth(truth_path);
    for (int f = 0; f < simulator.FrameCount(); ++f) {
      SimulatedFrame s = simulator.Render(f);
      truth << s.truth_json << "\n";
      out.truth_json.push_back(std::move(s.truth_json));
      out.frames.push_back(std::move(s.frame));
    }
    if (with_nav) {
      std::ofstream nav(nav_path);
      for (const TimedSentence& s : SimulateNavSentences(simulator.scene(), 0.0, duration_s))
        nav << FormatNavLogLine(s.time_s, s.sentence) << "\n";
    }
  }
  out.truth = ReadTruthFrames(truth_path);
  out.attitudes = ReadTruthAttitudes(truth_path);
  if (with_nav) out.nav = ReadNavLog(nav_path);
  fs::remove_all(dir);
  return out;
}

}  // namespace lookout::testing
