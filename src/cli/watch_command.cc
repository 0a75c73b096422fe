// lookout watch LEFT RIGHT --rig RIG: the whole pipeline on live cameras, headless (issue 8):
// a target line each second, each alert change as it happens (issue 19), optionally a tracks
// file, an alert log and a recording of the watch; own ship and alert commands from the bridge's
// navigation inputs, targets and alerts out to it (issue 18).
#include "cli/command.h"
#include "cli/health_log.h"
#include "cli/live_common.h"
#include "core/alert/alert_log.h"
#include "core/io/track_csv.h"
#include "core/pipeline/bridge_link.h"
#include "core/pipeline/options_io.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/pipeline/track_rows.h"
#include "core/util/check.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace lookout::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct WatchArgs {
  LiveOptions live;
  std::string rig;
  std::string tracks;            // empty: no tracks file
  std::string record;            // empty: no recording
  std::string alerts;            // alert log to write; empty: none
  std::vector<std::string> nav;  // navigation input URLs
  std::string nmea_out;          // TTM and alert sentences: an output URL or a file
  std::string options_file;
  std::string attitude = "auto";
  double duration_s = 0.0;  // 0: until Ctrl-C
  double connect_timeout_s = 15.0;
  double tolerance_ms = 0.0;
  std::string codec = "h264";
  std::string health;  // health log to write; empty: none
  double health_interval_s = 10.0;
};

// "#3 1234 m 012.3° 8.1 kn CPA 420 m in 6.5 min" for each target being tracked.
std::string TargetsLine(const FrameResult& result) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  int shown = 0;
  for (const Target& t : result.targets) {
    if (t.state != TrackState::kTracking) continue;
    text << (shown++ ? "  " : "") << "#" << t.id << " " << std::setprecision(0) << t.range_m
         << " m " << std::setprecision(1) << t.bearing_deg << " deg";
    if (std::isfinite(t.speed_kn)) text << " " << t.speed_kn << " kn";
    if (std::isfinite(t.cpa_m) && std::isfinite(t.tcpa_s) && t.tcpa_s > 0.0) {
      text << " CPA " << std::setprecision(0) << t.cpa_m << " m in " << std::setprecision(1)
           << t.tcpa_s / 60.0 << " min";
    }
  }
  return shown ? text.str() : "no targets tracked";
}

// "ALERT 12.3 s  alarm    raised        Target 3 CPA 0.03 NM in 0.8 min (active-unacknowledged)"
std::string AlertLine(const AlertChange& c) {
  char line[200];
  std::snprintf(line, sizeof(line), "ALERT %7.1f s  %-7s  %-12s  %s (%s)", c.time_s,
                AlertPriorityName(c.alert.priority), c.cause.c_str(), c.alert.text.c_str(),
                AlertStateName(c.alert.state));
  return line;
}

void RunWatch(WatchArgs args, const GlobalOptions& global) {
  args.live.pair_tolerance_s = args.tolerance_ms / 1e3;
  CheckNamingFlags([&] { args.live.Check(); });
  LOOKOUT_CHECK(!args.rig.empty()) << "--rig is needed: the cameras' calibration";
  const PipelineOptions options =
      args.options_file.empty() ? PipelineOptions{} : LoadPipelineOptions(args.options_file);
  OwnShipSetup own_ship;
  if (args.attitude == "level") own_ship.attitude = AttitudeFrom::kLevel;
  auto nav_feed = std::make_shared<NavFeed>(own_ship.nav);
  std::unique_ptr<FrameAnalyzer> analyzer =
      MakeLiveAnalyzer(args.rig, own_ship, args.nav.empty() ? nullptr : nav_feed);
  analyzer->SetOptions(std::make_shared<const PipelineOptions>(options));
  std::ofstream tracks;
  if (!args.tracks.empty()) {
    tracks.open(args.tracks);
    LOOKOUT_CHECK(tracks) << args.tracks << ": cannot write the tracks file";
    WriteTrackCsvHeader(tracks);
  }
  std::unique_ptr<AlertLogFile> alert_log;
  if (!args.alerts.empty()) alert_log = std::make_unique<AlertLogFile>(args.alerts);

  std::unique_ptr<HealthLog> health;
  if (!args.health.empty())
    health = std::make_unique<HealthLog>(args.health, args.health_interval_s);
  BridgeOutput bridge_out(args.nmea_out);
  BridgeInputs bridge_in(args.nav, nav_feed);

  CatchInterrupts();
  LiveStereoSource source(args.live);
  const std::optional<StereoFrame> first =
      WaitForPairs(&source, args.connect_timeout_s, global.json);
  if (!first) throw Error("interrupted before the cameras delivered a pair");
  std::unique_ptr<LiveRecorder> recorder;
  if (!args.record.empty()) {
    LiveRecordingSpec spec;
    spec.dir = args.record;
    spec.rig_path = args.rig;
    spec.codec = args.codec;
    recorder = StartLiveRecording(spec, args.live.left, args.live.right, first->left.size(),
                                  PairRate(source, 0.0));
    bridge_in.SetRecorder(
        [r = recorder.get()](double t, const std::string& s) { r->SubmitNav(t, s); });
  }

  const Clock::time_point start = Clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // A health row: the statuses are read only when one is due, not on every frame.
  const auto write_health = [&] {
    const RecorderStatus recording = recorder ? recorder->status() : RecorderStatus{};
    health->WriteRow(seconds(), source.status(), recorder ? &recording : nullptr);
  };
  double last_line_s = 0.0, process_ms = 0.0;
  int64_t frames = 0, failed = 0;
  std::string last_failure;
  std::map<int, Target> last_of;
  int64_t alerts_raised = 0;
  while (!Interrupted() && (args.duration_s <= 0.0 || seconds() < args.duration_s)) {
    if (health && health->Due(seconds())) write_health();  // frames or not
    StereoFrame frame;
    if (!source.NextFor(&frame, std::chrono::milliseconds(100))) continue;
    if (recorder) recorder->Submit(frame);
    // A central alert display's acknowledgements (ACN) before the frame that reports them.
    for (const AlertCommand& command : bridge_in.TakeCommands())
      analyzer->ApplyAlertCommand(command);
    try {
      const FrameResult result = analyzer->Analyze(frame);
      bridge_out.Send(result);
      ++frames;
      if (health) {
        health->AddFrame(source.NowS() - std::max(frame.left_time_s, frame.right_time_s));
      }
      process_ms += result.times.total_ms;
      for (const Target& t : result.targets) {
        last_of[t.id] = t;
        if (tracks.is_open()) WriteTrackCsvRow(tracks, ToTrackRow(result, t));
      }
      // Alert changes as they happen, not with the once-a-second status.
      if (alert_log) alert_log->Append(result.alert_changes);
      for (const AlertChange& c : result.alert_changes) {
        if (c.cause == "raised") ++alerts_raised;
        if (!global.json) std::cerr << AlertLine(c) << "\n";
      }
      if (!global.json && seconds() - last_line_s >= 1.0) {
        last_line_s = seconds();
        const RecorderStatus recording = recorder ? recorder->status() : RecorderStatus{};
        std::cerr << LiveStatusLine(source, recorder ? &recording : nullptr) << "\n  ";
        if (!args.nav.empty()) std::cerr << bridge_in.StatusLine() << "\n  ";
        std::cerr << TargetsLine(result) << "\n";
      }
    } catch (const Error& e) {
      ++failed;  // one bad frame (another image size, say) must not end the watch
      last_failure = e.what();
    }
  }
  if (health) write_health();  // the last row, at the end
  bridge_in.SetRecorder(nullptr);
  if (recorder) recorder->Stop();
  bridge_out.Finish();
  const LiveStatus live = source.status();
  source.Stop();
  if (tracks.is_open() && !tracks.flush()) throw Error(args.tracks + ": write failed (disk full?)");

  std::ostringstream text;
  text << "watched " << frames << " stereo frames in " << std::fixed << std::setprecision(1)
       << seconds() << " s (" << (frames ? process_ms / frames : 0.0) << " ms each), "
       << live.single_frames << " with one camera lost, " << live.dropped
       << " dropped while processing, " << live.cameras[0].reconnects + live.cameras[1].reconnects
       << " reconnections\n";
  if (failed) text << "  " << failed << " frames failed; the last: " << last_failure << "\n";
  const LatencySummary latency = health ? health->Overall() : LatencySummary{};
  if (health) {
    text << "  latency from capture to processed: median " << latency.p50_ms << " ms, 99th "
         << latency.p99_ms << " ms, 99.9th " << latency.p999_ms << " ms, max " << latency.max_ms
         << " ms (health log " << args.health << ")\n";
  }
  text << "  alerts raised: " << alerts_raised << "\n";
  if (!args.nav.empty()) text << "  " << bridge_in.StatusLine() << "\n";
  if (bridge_out.enabled()) text << "  " << bridge_out.Summary() << "\n";
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& [id, t] : last_of) {
    text << "  #" << id << " " << TrackStateName(t.state) << ", last at " << std::setprecision(0)
         << t.range_m << " m, bearing " << std::setprecision(1) << t.bearing_deg << " deg\n";
    targets.push_back({{"id", id},
                       {"state", TrackStateName(t.state)},
                       {"range_m", t.range_m},
                       {"bearing_deg", t.bearing_deg}});
  }
  if (recorder) {
    const RecorderStatus status = recorder->status();
    text << "  recorded " << status.frames_written << " pairs to " << args.record << "\n";
    if (!status.stopped_because.empty()) text << "  " << status.stopped_because << "\n";
  }
  Emit(global,
       {{"frames", frames},
        {"failed_frames", failed},
        {"ms_per_frame", frames ? process_ms / frames : 0.0},
        {"single_frames", live.single_frames},
        {"dropped", live.dropped},
        {"alerts_raised", alerts_raised},
        {"nmea_sentences", bridge_out.sentences()},
        {"offset_ms", live.pairing.offset_s * 1e3},
        {"latency_ms",
         {{"p50", latency.p50_ms},
          {"p99", latency.p99_ms},
          {"p999", latency.p999_ms},
          {"max", latency.max_ms}}},
        {"targets", targets}},
       text.str());
}

}  // namespace

void AddWatchCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<WatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "watch",
      "Run the whole pipeline on two live cameras (same sources as `record`): a status and "
      "target line each second, each alert change as it happens, optionally a tracks file, an "
      "alert log and a recording; Ctrl-C stops");
  cmd->add_option("left", args->live.left, "Left (port) camera source")->required();
  cmd->add_option("right", args->live.right, "Right (starboard) camera source")->required();
  cmd->add_option("--rig", args->rig, "The cameras' rig calibration")->required();
  cmd->add_option("-o,--tracks", args->tracks, "Write the tracks file (as `lookout process`)");
  cmd->add_option("--record", args->record, "Also record the cameras into this directory");
  cmd->add_option("--alerts", args->alerts,
                  "Append every alert change to this alert log (alerts.csv format)");
  cmd->add_option("--nav", args->nav,
                  "Navigation input (own ship, AIS, ACN), repeatable: udp://:10110, "
                  "tcp://HOST:PORT, serial:///dev/ttyUSB0?baud=38400, gpsd://localhost:2947, "
                  "file:LOG; recorded into nav.nmea with --record");
  cmd->add_option("--nmea-out", args->nmea_out,
                  "Targets (TTM) and alerts (ALF, ALC, HBT) to the bridge: udp://HOST:PORT, "
                  "tcp-server://:PORT or a file of timed lines");
  cmd->add_option("--codec", args->codec, "Recording video coding: h264, utvideo or ffv1")
      ->check(CLI::IsMember({"h264", "utvideo", "ffv1"}));
  cmd->add_option("--options", args->options_file, "Pipeline options file");
  cmd->add_option("--attitude", args->attitude, "auto (sea-sky line, hull points) or level")
      ->check(CLI::IsMember({"auto", "level"}));
  cmd->add_option("--duration-s", args->duration_s, "Stop after this many seconds (0: Ctrl-C)");
  cmd->add_option("--health", args->health,
                  "Write a health log (CSV): memory, descriptors, threads, frames, drops and "
                  "latency percentiles every --health-interval-s (scripts/soak.sh)");
  cmd->add_option("--health-interval-s", args->health_interval_s,
                  "Seconds between the health log's rows (default 10)");
  cmd->add_option("--connect-timeout-s", args->connect_timeout_s,
                  "Give up when no pair came within this time (default 15)");
  cmd->add_option("--tolerance-ms", args->tolerance_ms,
                  "Pair images at most this far apart (default: half a frame period)");
  cmd->callback([args, &global] { RunWatch(*args, global); });
}

}  // namespace lookout::cli
