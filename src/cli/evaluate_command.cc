#include "cli/command.h"
#include "core/eval/track_evaluation.h"
#include "core/io/recording.h"
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"
#include "core/util/check.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

namespace lookout::cli {
namespace {

struct EvaluateArgs {
  std::string recording;
  std::string tracks;
  TrackEvaluationOptions options;
};

// NaN (unknown) is null in JSON and "-" in the table.
nlohmann::json Value(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

std::string Cell(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

nlohmann::json ErrorsJson(const TrackErrors& e) {
  return {{"frames", e.frames},
          {"position_rmse_m", Value(e.position_rmse_m)},
          {"range_error_rms_percent", Value(e.range_error_rms_percent)},
          {"course_error_rms_deg", Value(e.course_error_rms_deg)},
          {"speed_error_rms_kn", Value(e.speed_error_rms_kn)},
          {"cpa_error_rms_m", Value(e.cpa_error_rms_m)}};
}

nlohmann::json TargetJson(const TargetEvaluation& t) {
  return {{"name", t.name},
          {"type", t.type},
          {"visible_s", t.visible_s},
          {"tracked_s", t.tracked_s},
          {"first_visible_s", Value(t.first_visible_s)},
          {"first_track_s", Value(t.first_track_s)},
          {"time_to_track_s", Value(t.time_to_track_s)},
          {"ids", t.ids},
          {"id_switches", t.id_switches},
          {"missed", t.missed},
          {"all", ErrorsJson(t.all)},
          {"settled", ErrorsJson(t.settled)}};
}

std::string IdList(const std::vector<int>& ids) {
  std::string list;
  for (int id : ids) list += (list.empty() ? "" : " ") + std::to_string(id);
  return list.empty() ? "-" : list;
}

// The per-target table: position and range over all tracked frames, course, speed and CPA
// once settled (the goals of issue 4 are stated that way).
std::string Table(const TrackEvaluation& e) {
  std::ostringstream text;
  char row[256];
  std::snprintf(row, sizeof(row), "  %-16s %-9s %8s %9s %6s %-8s %3s %9s %7s %9s %8s %7s\n",
                "target", "type", "visible_s", "to_track_s", "trk_%", "ids", "sw", "pos_rms_m",
                "range_%", "course_deg", "speed_kn", "cpa_m");
  text << row;
  for (const TargetEvaluation& t : e.targets) {
    if (t.visible_s <= 0.0) {
      std::snprintf(row, sizeof(row), "  %-16s %-9s   not visible within range\n",
                    t.name.substr(0, 16).c_str(), t.type.c_str());
      text << row;
      continue;
    }
    const std::string to_track = t.missed ? "missed" : Cell("%.1f", t.time_to_track_s);
    std::snprintf(row, sizeof(row), "  %-16s %-9s %8.1f %9s %6.0f %-8s %3d %9s %7s %9s %8s %7s\n",
                  t.name.substr(0, 16).c_str(), t.type.c_str(), t.visible_s, to_track.c_str(),
                  100.0 * t.tracked_s / t.visible_s, IdList(t.ids).c_str(), t.id_switches,
                  Cell("%.1f", t.all.position_rmse_m).c_str(),
                  Cell("%.2f", t.all.range_error_rms_percent).c_str(),
                  Cell("%.2f", t.settled.course_error_rms_deg).c_str(),
                  Cell("%.2f", t.settled.speed_error_rms_kn).c_str(),
                  Cell("%.0f", t.settled.cpa_error_rms_m).c_str());
    text << row;
  }
  return text.str();
}

void RunEvaluate(const EvaluateArgs& args, const GlobalOptions& global) {
  CheckNamingFlags([&args] { args.options.Check(); });
  const RecordingReader reader(args.recording);
  if (!reader.HasTruth()) {
    throw Error(args.recording + ": no ground truth (" + recording_files::kTruth +
                "): evaluate needs a simulated recording (lookout sim)");
  }
  const std::vector<TruthFrame> truth = ReadTruthFrames(reader.TruthPath());
  const std::vector<TrackRow> rows = ReadTrackCsv(args.tracks);
  const TrackEvaluation e = EvaluateTracks(truth, rows, args.options);

  std::ostringstream text;
  text << "evaluated " << args.tracks << " against " << args.recording << ": " << truth.size()
       << " frames (" << Cell("%.1f", e.duration_s) << " s), " << e.tracks << " tracks\n"
       << "  scored within " << args.options.max_range_m << " m; course, speed and CPA errors "
       << "are RMS from " << args.options.settle_s
       << " s after the first track (-: no frame that late was tracked)\n\n"
       << Table(e) << "\n"
       << "overall: " << Cell("%.2f", e.false_tracks_per_min) << " false tracks per minute ("
       << e.false_track_ids.size() << ": ids " << IdList(e.false_track_ids) << "), "
       << e.id_switches << " ID switches, " << e.missed_targets << " missed targets\n";
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetEvaluation& t : e.targets) targets.push_back(TargetJson(t));
  Emit(global,
       {{"recording", args.recording},
        {"tracks_file", args.tracks},
        {"frames", truth.size()},
        {"duration_s", e.duration_s},
        {"max_range_m", args.options.max_range_m},
        {"settle_s", args.options.settle_s},
        {"tracks", e.tracks},
        {"targets", targets},
        {"false_tracks", e.false_track_ids.size()},
        {"false_track_ids", e.false_track_ids},
        {"false_tracks_per_min", Value(e.false_tracks_per_min)},
        {"id_switches", e.id_switches},
        {"missed_targets", e.missed_targets}},
       text.str());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Score a tracks file (lookout process) against a simulated recording's ground truth");
  sub->add_option("recording", args->recording, "Recording directory with truth.jsonl")->required();
  sub->add_option("tracks", args->tracks, "Tracks CSV written by lookout process")->required();
  sub->add_option("--max-range-m", args->options.max_range_m,
                  "Score targets within this range, m (default 3000)");
  sub->add_option(
      "--settle-s", args->options.settle_s,
      "Score course, speed and CPA from this long after the first track, s (default 60)");
  sub->callback([args, &global] { RunEvaluate(*args, global); });
}

}  // namespace lookout::cli
