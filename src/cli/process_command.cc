// lookout process: the whole pipeline over a recording, one CSV row per target per frame.
#include "cli/ais_summary.h"
#include "cli/command.h"
#include "core/alert/alert_log.h"
#include "core/bridge/bridge_reporter.h"
#include "core/horizon/motion_csv.h"
#include "core/io/nav_log.h"
#include "core/io/recording.h"
#include "core/io/track_csv.h"
#include "core/pipeline/bridge_link.h"
#include "core/pipeline/options_io.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/pipeline/track_rows.h"
#include "core/util/check.h"

#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace lookout::cli {
namespace {

struct ProcessArgs {
  std::string recording;
  std::string output;
  std::string options_file;
  std::string motion_csv;  // empty: none
  std::string alerts;      // alert log to write; empty: none
  std::string nmea_out;    // TTM and ALF stream: a file (timed lines) or an output URL
  std::string attitude = "auto";
  bool tll = false;            // TLL beside each TTM in the NMEA output
  double own_speed_kn = -1.0;  // < 0: from nav.nmea, else the truth, else unknown (relative)
  int64_t frames = -1;
};

// Own ship as the flags say: attitude measured from the images (auto), from the truth or level;
// speed given, else own motion from the recording's nav.nmea, else from its truth.
OwnShipSetup OwnShipFromArgs(const ProcessArgs& args) {
  OwnShipSetup setup;
  if (args.attitude == "truth") setup.attitude = AttitudeFrom::kTruth;
  if (args.attitude == "level") setup.attitude = AttitudeFrom::kLevel;
  if (args.own_speed_kn >= 0.0) setup.speed_kn = args.own_speed_kn;
  return setup;
}

void RunProcess(const ProcessArgs& args, const GlobalOptions& global) {
  RecordingReader reader(args.recording);
  const OwnShipSetup own_ship = OwnShipFromArgs(args);
  const std::unique_ptr<FrameAnalyzer> analyzer = MakeRecordingAnalyzer(reader, own_ship);
  analyzer->SetOptions(std::make_shared<const PipelineOptions>(
      args.options_file.empty() ? PipelineOptions{} : LoadPipelineOptions(args.options_file)));
  const std::string own_ship_text = RecordingOwnShip(reader, own_ship)->Describe();

  std::ofstream csv(args.output);
  if (!csv) throw Error(args.output + ": cannot write the tracks file");
  WriteTrackCsvHeader(csv);
  std::ofstream motion_csv;
  if (!args.motion_csv.empty()) {
    motion_csv.open(args.motion_csv);
    if (!motion_csv) throw Error(args.motion_csv + ": cannot write the motion file");
    WriteMotionCsvHeader(motion_csv);
  }
  const int64_t total =
      args.frames >= 0 ? std::min(args.frames, reader.frame_count()) : reader.frame_count();
  ProgressBar bar(global, "processing");
  int64_t frames = 0, rows = 0;
  double motion_ms = 0.0, measure_ms = 0.0, track_ms = 0.0;
  std::map<std::string, int64_t> attitude_sources;  // frames per AttitudeSource
  std::ofstream alert_log;
  if (!args.alerts.empty()) {
    alert_log.open(args.alerts);
    if (!alert_log) throw Error(args.alerts + ": cannot write the alert log");
    WriteAlertLogHeader(alert_log);
  }
  // Targets and alerts as the bridge would get them: into a file as timed lines (the nav.nmea
  // format, replayable by `lookout nav file:`), or live to an output URL.
  BridgeReportOptions report_options;
  report_options.tll = args.tll;
  BridgeOutput bridge(args.nmea_out, report_options);
  std::vector<AlertChange> raised;  // every alert raised, for the summary
  std::map<int, Target> last_of;    // by number, the last report of each target seen
  std::map<int, int> lives;         // how many targets carried each number
  AisSummary ais;
  AisResiduals residuals;
  StereoFrame frame;
  while (frames < total && reader.ReadNext(&frame)) {
    const FrameResult r = analyzer->Analyze(frame);
    motion_ms += r.times.motion_ms;
    measure_ms += r.times.total_ms - r.times.track_ms - r.times.motion_ms;
    track_ms += r.times.track_ms;
    ++attitude_sources[AttitudeSourceName(r.motion.source)];
    if (motion_csv.is_open()) WriteMotionCsvRow(motion_csv, r.frame_index, r.time_s, r.motion);
    bridge.Send(r);
    for (const AlertChange& c : r.alert_changes) {
      if (alert_log.is_open()) WriteAlertLogRow(alert_log, c);
      if (c.cause == "raised") raised.push_back(c);
    }
    ais.Add(r);
    residuals = r.ais_residuals;
    for (const Target& t : r.targets) {
      WriteTrackCsvRow(csv, ToTrackRow(r, t));
      ++rows;
      if (last_of.count(t.id) == 0 || last_of[t.id].first_seen_s != t.first_seen_s) ++lives[t.id];
      last_of[t.id] = t;
    }
    ++frames;
    bar.Update(frames, total);
  }
  csv.flush();
  if (!csv) throw Error(args.output + ": write failed (disk full?)");
  if (motion_csv.is_open() && !motion_csv.flush())
    throw Error(args.motion_csv + ": write failed (disk full?)");
  bridge.Finish();
  if (alert_log.is_open() && !alert_log.flush())
    throw Error(args.alerts + ": write failed (disk full?)");

  std::ostringstream text;
  text << "processed " << frames << " frames of " << args.recording << " -> " << args.output << " ("
       << rows << " rows)\n"
       << "  " << own_ship_text << "\n"
       << "  attitude per frame:";
  for (const auto& [source, count] : attitude_sources) text << " " << source << " " << count;
  text << "\n  per frame: motion " << (frames ? motion_ms / frames : 0.0) << " ms, measurement "
       << (frames ? measure_ms / frames : 0.0) << " ms, tracking "
       << (frames ? track_ms / frames : 0.0) << " ms\n"
       << "  targets (last report):\n";
  nlohmann::json targets = nlohmann::json::array();
  char line[200];
  for (const auto& [id, t] : last_of) {
    std::snprintf(line, sizeof(line),
                  "    %2d  %-9s  first %6.1f s  range %7.0f m  bearing %5.1f  course %5.1f  "
                  "speed %5.1f kn%s  CPA %6.0f m  TCPA %6.0f s\n",
                  id, TrackStateName(t.state), t.first_seen_s, t.range_m, t.bearing_deg,
                  t.course_deg, t.speed_kn, t.true_motion_valid ? "" : " (relative)", t.cpa_m,
                  t.tcpa_s);
    text << line;
    const TargetIdentity* identity = ais.LastIdentity(id);
    const bool fused = identity != nullptr && identity->source == TargetSource::kFused;
    if (fused) text << "        AIS " << identity->mmsi << " " << identity->name << "\n";
    const auto number = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    targets.push_back(
        {{"id", id},
         {"state", TrackStateName(t.state)},
         {"first_seen_s", t.first_seen_s},
         {"range_m", number(t.range_m)},
         {"bearing_deg", number(t.bearing_deg)},
         {"course_deg", number(t.course_deg)},
         {"speed_kn", number(t.speed_kn)},
         {"true_motion", t.true_motion_valid},
         {"cpa_m", number(t.cpa_m)},
         {"tcpa_s", number(t.tcpa_s)},
         {"numbered_targets", lives[id]},
         {"source", TargetSourceName(fused ? TargetSource::kFused : TargetSource::kCamera)},
         {"mmsi", fused ? nlohmann::json(identity->mmsi) : nlohmann::json()},
         {"name", fused ? identity->name : ""}});
  }
  text << ais.Text(residuals);
  text << "  alerts raised: " << raised.size() << "\n";
  if (bridge.enabled()) text << "  " << bridge.Summary() << "\n";
  nlohmann::json alerts = nlohmann::json::array();
  for (const AlertChange& c : raised) {
    std::snprintf(line, sizeof(line), "    %6.1f s  %-7s  %s\n", c.time_s,
                  AlertPriorityName(c.alert.priority), c.alert.text.c_str());
    text << line;
    alerts.push_back({{"time_s", c.time_s},
                      {"alert_id", c.alert.key.identifier},
                      {"instance", c.alert.key.instance},
                      {"priority", AlertPriorityName(c.alert.priority)},
                      {"text", c.alert.text}});
  }
  Emit(global,
       {{"recording", args.recording},
        {"alerts", alerts},
        {"output", args.output},
        {"frames", frames},
        {"rows", rows},
        {"motion_ms_per_frame", frames ? motion_ms / frames : 0.0},
        {"measure_ms_per_frame", frames ? measure_ms / frames : 0.0},
        {"attitude_sources", attitude_sources},
        {"track_ms_per_frame", frames ? track_ms / frames : 0.0},
        {"own_ship", own_ship_text},
        {"ais", ais.Json(residuals)},
        {"targets", targets}},
       text.str());
}

}  // namespace

void AddProcessCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ProcessArgs>();
  CLI::App* sub = app.add_subcommand(
      "process", "Measure and track every frame: one CSV row per target per frame");
  sub->add_option("recording", args->recording, "Recording directory")->required();
  sub->add_option("-o,--output", args->output, "Tracks CSV to write")->required();
  sub->add_option("--options", args->options_file,
                  "Pipeline options (YAML: measurement keys, and tracking: {...})");
  sub->add_option(
      "--motion-csv", args->motion_csv,
      "Also write each frame's attitude, sea-sky lines and hull-point camera rotations (CSV)");
  sub->add_option("--alerts", args->alerts,
                  "Also write every change of an alert's state (alerts.csv format)");
  sub->add_option(
      "--nmea-out", args->nmea_out,
      "Also give the targets (TTM, 1 Hz each, L when dropped; a fused target under its AIS "
      "name) and alert changes (ALF) "
      "as the bridge would get them: a file (lines '<time_s> <sentence>') or an "
      "output URL (udp://HOST:PORT, tcp-server://:PORT)");
  sub->add_option("--attitude", args->attitude,
                  "Own-ship attitude: auto (measured from the sea-sky line and hull points), "
                  "level, truth (simulations)")
      ->check(CLI::IsMember({"auto", "level", "truth"}));
  sub->add_flag("--tll", args->tll,
                "With --nmea-out, also a TLL (latitude and longitude) beside each TTM while own "
                "position and heading are valid (off by default: OpenCPN lets a TLL overwrite the "
                "TTM's course and speed)");
  sub->add_option("--own-speed-kn", args->own_speed_kn,
                  "Own speed over ground along the heading for true vectors (default: heading, "
                  "COG and SOG from the recording's nav.nmea, else its truth, else unknown: "
                  "relative motion only)")
      ->check(CLI::Range(0.0, 60.0));
  sub->add_option("--frames", args->frames, "Process only the first N frames")
      ->check(CLI::NonNegativeNumber);
  sub->callback([args, &global] { RunProcess(*args, global); });
}

}  // namespace lookout::cli
