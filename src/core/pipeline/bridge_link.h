#pragma once

#include "core/alert/bridge_alerts.h"
#include "core/bridge/bridge_reporter.h"
#include "core/bridge/nav_input.h"
#include "core/bridge/nmea_output.h"
#include "core/pipeline/frame_result.h"
#include "core/pipeline/nav_feed.h"

#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lookout {

// The bridge network of a run (issue 18), for the CLI's watch, record and process and the GUI:
// navigation inputs in, Lookout's targets and alerts out.

// What the target sentences take from own ship's state at a frame: heading, position, UTC.
OwnShipFix BridgeFix(const OwnShipInput& own);

// Targets and alerts as the bridge gets them (TTM, ALF, ALC, HBT: BridgeReporter) to a
// destination: an output URL (udp://, tcp-server://) or a file of timed lines (the nav.nmea
// format, replayable by `lookout nav file:`). An empty destination sends nothing.
class BridgeOutput {
 public:
  // Throws lookout::Error naming the destination when it cannot be opened.
  explicit BridgeOutput(const std::string& destination, BridgeReportOptions options = {});
  void Send(const FrameResult& result);
  // Throws naming the file when what was written did not reach the disk.
  void Finish();
  bool enabled() const { return output_ || file_.is_open(); }
  int64_t sentences() const { return sentences_; }
  // "NMEA out: 123 sentences (TTM, ALF, ALC, HBT) -> udp://127.0.0.1:10110 (2 failed: ...)"
  std::string Summary() const;

 private:
  std::string destination_;
  std::unique_ptr<NmeaOutput> output_;
  std::ofstream file_;
  BridgeReporter reporter_;
  int64_t sentences_ = 0;
};

// Navigation inputs by URL (udp://, tcp://, serial://, gpsd://, file:), each on its own thread:
// what they decode goes into `feed` (own ship for the pipeline), every line to the recorder
// (a recording's nav.nmea) once there is one, and an ACN for our alerts (a central alert
// display acknowledging or silencing) into a queue the processing loop applies.
class BridgeInputs {
 public:
  // Throws lookout::Error naming a URL that does not parse.
  BridgeInputs(const std::vector<std::string>& urls, std::shared_ptr<NavFeed> feed);
  ~BridgeInputs();
  // Receives every line with its receive time (steady seconds), on the inputs' threads; empty:
  // none. LiveRecorder::SubmitNav fits.
  using Recorder = std::function<void(double time_s, const std::string& sentence)>;
  void SetRecorder(Recorder recorder);
  // Alert commands received since the last call.
  std::vector<AlertCommand> TakeCommands();
  // "nav udp://:10110 connected, 1234 lines (2 rejected: ...)" per input; empty without inputs.
  std::string StatusLine() const;

 private:
  void Received(const NavLine& line, const std::string& text, double time_s);

  std::shared_ptr<NavFeed> feed_;
  std::vector<std::unique_ptr<NavInput>> inputs_;
  mutable std::mutex mutex_;
  Recorder recorder_;
  std::vector<AlertCommand> commands_;
};

}  // namespace lookout
