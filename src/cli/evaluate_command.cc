#include "cli/command.h"
#include "core/alert/alert_log.h"
#include "core/eval/alarm_evaluation.h"
#include "core/eval/track_evaluation.h"
#include "core/io/recording.h"
#include "core/io/track_csv.h"
#include "core/io/truth_file.h"
#include "core/pipeline/options_io.h"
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
  std::string alerts;        // the run's alerts.csv: score its CPA alarms; empty: not
  std::string options_file;  // the run's pipeline options (its CPA and TCPA limits)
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

nlohmann::json QuantilesJson(const ErrorQuantiles& q) {
  return {{"count", q.count}, {"median", Value(q.median)}, {"p95", Value(q.p95)}};
}

nlohmann::json VectorErrorsJson(const VectorErrors& e) {
  return {{"course_deg", QuantilesJson(e.course_deg)}, {"speed_kn", QuantilesJson(e.speed_kn)}};
}

nlohmann::json SwitchesJson(const std::vector<TargetEvaluation::Switch>& switches) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : switches) {
    out.push_back({{"time_s", s.time_s}, {"from_id", s.from_id}, {"to_id", s.to_id}});
  }
  return out;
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
          {"settled", ErrorsJson(t.settled)},
          {"scored_frames", t.scored_frames},
          {"duplicate_frames", t.duplicate_frames},
          {"duplicate_share", Value(t.duplicate_share)},
          {"longest_duplicate_s", t.longest_duplicate_s},
          {"tracks_on", t.tracks_on},
          {"first_valid_vector_s", Value(t.first_valid_vector_s)},
          {"time_to_valid_vector_s", Value(t.time_to_valid_vector_s)},
          {"vector_errors", VectorErrorsJson(t.vector_errors)},
          {"mot_switches", SwitchesJson(t.mot_switches)}};
}

nlohmann::json SummaryJson(const TrackEvaluation& e) {
  const DuplicateSummary& d = e.duplicates;
  const ClearMot& m = e.clear_mot;
  const IdentityScores& id = e.identity;
  nlohmann::json assignment = nlohmann::json::array();
  for (const auto& [truth, track] : id.assignment) assignment.push_back({truth, track});
  return {{"duplicates",
           {{"scored_target_frames", d.scored_target_frames},
            {"duplicate_target_frames", d.duplicate_target_frames},
            {"share", Value(d.share)},
            {"frames_with_targets", d.frames_with_targets},
            {"frames_with_duplicates", d.frames_with_duplicates},
            {"frame_share", Value(d.frame_share)},
            {"longest_s", d.longest_s},
            {"longest_target", d.longest_target}}},
          {"fragmentation",
           {{"tracks_per_target", Value(e.tracks_per_target)},
            {"targets_with_tracks", e.targets_with_tracks}}},
          {"clear_mot",
           {{"mota", Value(m.mota)},
            {"motp_m", Value(m.motp_m)},
            {"truth", m.truth},
            {"matches", m.matches},
            {"misses", m.misses},
            {"false_positives", m.false_positives},
            {"switches", m.switches}}},
          {"identity",
           {{"idf1", Value(id.idf1)},
            {"idp", Value(id.idp)},
            {"idr", Value(id.idr)},
            {"idtp", id.idtp},
            {"idfp", id.idfp},
            {"idfn", id.idfn},
            {"truth", id.truth},
            {"hypotheses", id.hypotheses}}},
          {"valid_vector",
           {{"rule", e.valid_vector_rule},
            {"targets_with", e.targets_with_valid_vector},
            {"targets_without", e.targets_without_valid_vector},
            {"time_to_valid_median_s", Value(e.time_to_valid_vector_median_s)},
            {"time_to_valid_max_s", Value(e.time_to_valid_vector_max_s)}}},
          {"vector_errors", VectorErrorsJson(e.vector_errors)}};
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

// The per-target table of issue 20: duplicates, fragmentation, valid vectors and their errors.
std::string ObjectTable(const TrackEvaluation& e) {
  std::ostringstream text;
  char row[256];
  std::snprintf(row, sizeof(row), "  %-16s %5s %9s %3s %8s %10s %7s %7s %7s %7s  %s\n", "target",
                "dup_%", "dup_max_s", "mme", "valid_s", "to_valid_s", "crs_med", "crs_p95",
                "spd_med", "spd_p95", "tracks on it");
  text << row;
  for (const TargetEvaluation& t : e.targets) {
    if (t.scored_frames == 0) continue;
    const VectorErrors& v = t.vector_errors;
    const std::string tracks = std::to_string(t.tracks_on.size()) + ": " + IdList(t.tracks_on);
    std::snprintf(row, sizeof(row), "  %-16s %5s %9.1f %3d %8s %10s %7s %7s %7s %7s  %s\n",
                  t.name.substr(0, 16).c_str(), Cell("%.1f", 100.0 * t.duplicate_share).c_str(),
                  t.longest_duplicate_s, static_cast<int>(t.mot_switches.size()),
                  Cell("%.1f", t.first_valid_vector_s).c_str(),
                  Cell("%.1f", t.time_to_valid_vector_s).c_str(),
                  Cell("%.2f", v.course_deg.median).c_str(), Cell("%.2f", v.course_deg.p95).c_str(),
                  Cell("%.2f", v.speed_kn.median).c_str(), Cell("%.2f", v.speed_kn.p95).c_str(),
                  tracks.c_str());
    text << row;
  }
  return text.str();
}

// "CLEAR-MOT mismatches: ferry 31.2 s 3 -> 7, ..." when there are any.
std::string SwitchList(const TrackEvaluation& e) {
  std::string list;
  char item[96];
  for (const TargetEvaluation& t : e.targets) {
    for (const auto& s : t.mot_switches) {
      std::snprintf(item, sizeof(item), "%s%s %.1f s %d -> %d", list.empty() ? "" : ", ",
                    t.name.c_str(), s.time_s, s.from_id, s.to_id);
      list += item;
    }
  }
  return list.empty() ? "" : "CLEAR-MOT mismatches: " + list + "\n";
}

std::string Summary(const TrackEvaluation& e) {
  const DuplicateSummary& d = e.duplicates;
  const ClearMot& m = e.clear_mot;
  const IdentityScores& id = e.identity;
  const VectorErrors& v = e.vector_errors;
  std::ostringstream text;
  text << "duplicates: " << Cell("%.1f", 100.0 * d.share) << " % of target-frames ("
       << d.duplicate_target_frames << " of " << d.scored_target_frames << "), "
       << Cell("%.1f", 100.0 * d.frame_share) << " % of frames (" << d.frames_with_duplicates
       << " of " << d.frames_with_targets << "), longest " << Cell("%.1f", d.longest_s) << " s"
       << (d.longest_target.empty() ? "" : " (" + d.longest_target + ")") << "\n"
       << SwitchList(e) << "fragmentation: " << Cell("%.2f", e.tracks_per_target)
       << " tracks per tracked target (" << e.targets_with_tracks << " targets)\n"
       << "CLEAR-MOT: MOTA " << Cell("%.3f", m.mota) << ", MOTP " << Cell("%.1f", m.motp_m)
       << " m (truth " << m.truth << ", matches " << m.matches << ", misses " << m.misses
       << ", false positives " << m.false_positives << ", switches " << m.switches << ")\n"
       << "identity: IDF1 " << Cell("%.3f", id.idf1) << ", IDP " << Cell("%.3f", id.idp) << ", IDR "
       << Cell("%.3f", id.idr) << " (IDTP " << id.idtp << ", IDFP " << id.idfp << ", IDFN "
       << id.idfn << ")\n"
       << "valid vector, judged " << e.valid_vector_rule << ": " << e.targets_with_valid_vector
       << " of " << e.targets_with_tracks << " tracked targets, time to it median "
       << Cell("%.1f", e.time_to_valid_vector_median_s) << " s, max "
       << Cell("%.1f", e.time_to_valid_vector_max_s) << " s\n"
       << "vector error once valid: course median " << Cell("%.2f", v.course_deg.median)
       << " deg, p95 " << Cell("%.2f", v.course_deg.p95) << " deg; speed median "
       << Cell("%.2f", v.speed_kn.median) << " kn, p95 " << Cell("%.2f", v.speed_kn.p95) << " kn\n";
  return text.str();
}

// Issue 19's figures: per target with a true CPA condition, the delay to its alarm.
std::string AlarmText(const AlarmEvaluation& a, const AlarmEvaluationOptions& o) {
  std::ostringstream text;
  char row[200];
  text << "CPA alarms (limits " << o.limits.cpa_limit_m << " m, " << o.limits.tcpa_limit_s
       << " s; false: on a target never within " << o.false_factor << "x of them):\n";
  std::snprintf(row, sizeof(row), "  %-16s %11s %12s %8s %8s  %s\n", "target", "condition_s",
                "confirmed_s", "alarm_s", "delay_s", "");
  text << row;
  for (const TargetAlarm& t : a.targets) {
    if (!t.condition && std::isnan(t.alarm_s)) continue;
    std::snprintf(row, sizeof(row), "  %-16s %11s %12s %8s %8s  %s\n", t.name.substr(0, 16).c_str(),
                  Cell("%.1f", t.condition_s).c_str(), Cell("%.1f", t.confirmed_s).c_str(),
                  Cell("%.1f", t.alarm_s).c_str(), Cell("%.1f", t.delay_s).c_str(),
                  t.missed ? "MISSED" : (!t.near ? "false (never near)" : ""));
    text << row;
  }
  text << "alarms: " << a.alarms << ", delay median " << Cell("%.1f", a.median_delay_s)
       << " s, worst " << Cell("%.1f", a.worst_delay_s) << " s; missed " << a.missed << "; false "
       << a.false_alarms << " (" << Cell("%.1f", a.false_per_hour) << " per hour)\n";
  for (const std::string& f : a.false_alarm_texts) text << "  false: " << f << "\n";
  return text.str();
}

nlohmann::json AlarmJson(const AlarmEvaluation& a) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetAlarm& t : a.targets) {
    targets.push_back({{"name", t.name},
                       {"condition", t.condition},
                       {"near", t.near},
                       {"condition_s", Value(t.condition_s)},
                       {"confirmed_s", Value(t.confirmed_s)},
                       {"alarm_s", Value(t.alarm_s)},
                       {"delay_s", Value(t.delay_s)},
                       {"missed", t.missed}});
  }
  return {{"targets", targets},
          {"alarms", a.alarms},
          {"false_alarms", a.false_alarms},
          {"false_alarm_texts", a.false_alarm_texts},
          {"missed", a.missed},
          {"median_delay_s", Value(a.median_delay_s)},
          {"worst_delay_s", Value(a.worst_delay_s)},
          {"hours", a.hours},
          {"false_per_hour", a.false_per_hour}};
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
       << e.id_switches << " ID switches, " << e.missed_targets << " missed targets\n\n"
       << "duplicates (two or more tracks lying on one target), CLEAR-MOT mismatches (mme), "
       << "valid vectors (valid_s: first time; to_valid_s: from first visible), their errors "
       << "once valid (median and 95th percentile of |error|) and fragmentation (tracks on it):\n"
       << ObjectTable(e) << "\n"
       << Summary(e);
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetEvaluation& t : e.targets) targets.push_back(TargetJson(t));
  nlohmann::json json = {{"recording", args.recording},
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
                         {"missed_targets", e.missed_targets}};
  json.update(SummaryJson(e));
  if (!args.alerts.empty()) {
    AlarmEvaluationOptions alarm_options;
    if (!args.options_file.empty())
      alarm_options.limits = LoadPipelineOptions(args.options_file).alerts.targets;
    const AlarmEvaluation alarms =
        EvaluateAlarms(truth, rows, AssociateTracks(truth, rows, args.options.gate),
                       ReadAlertLog(args.alerts), alarm_options);
    text << "\n" << AlarmText(alarms, alarm_options);
    json["alarms"] = AlarmJson(alarms);
  }
  Emit(global, json, text.str());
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
  sub->add_option("--valid-course-deg", args->options.valid_course_deg,
                  "A vector is valid once its course stays within this of the truth, deg "
                  "(default 3)");
  sub->add_option("--valid-speed-kn", args->options.valid_speed_kn,
                  "... and its speed within this, kn (default 0.5)");
  sub->add_option("--valid-hold-s", args->options.valid_hold_s,
                  "... for this long, s (default 10)");
  sub->add_option("--alerts", args->alerts,
                  "The run's alert log (lookout process --alerts): score its CPA alarms against "
                  "the true CPA and TCPA (delay, missed, false per hour)");
  sub->add_option("--options", args->options_file,
                  "The run's pipeline options file, for its CPA and TCPA limits");
  sub->callback([args, &global] { RunEvaluate(*args, global); });
}

}  // namespace lookout::cli
