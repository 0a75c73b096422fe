#include "gui/live_alert_log.h"

#include <exception>
#include <filesystem>
#include <set>
#include <system_error>
#include <utility>

namespace lookout::gui {
namespace {

// The alerts standing when a log opens, minus those this frame's changes log anyway.
std::vector<AlertChange> Standing(const FrameResult& result) {
  std::set<AlertKey> changed;
  for (const AlertChange& c : result.alert_changes) changed.insert(c.alert.key);
  std::vector<AlertChange> standing;
  for (const Alert& a : result.alerts) {
    if (changed.count(a.key)) continue;
    standing.push_back({result.time_s, a, "standing"});
  }
  return standing;
}

}  // namespace

std::string DayLogName(const QDate& day) {
  return "alerts-" + day.toString(QStringLiteral("yyyy-MM-dd")).toStdString() + ".csv";
}

std::string LiveAlertLog::Retarget(std::unique_ptr<AlertLogFile>* sink, std::string* failed_path,
                                   const std::string& path, const FrameResult& result) {
  if (*sink && (*sink)->path() == path) return {};
  sink->reset();
  if (path.empty() || path == *failed_path) return {};
  failed_path->clear();
  try {
    std::error_code ignored;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
    *sink = std::make_unique<AlertLogFile>(path);
    (*sink)->Append(Standing(result));
  } catch (const std::exception& e) {
    sink->reset();
    *failed_path = path;
    return e.what();
  }
  return {};
}

std::string LiveAlertLog::Log(const FrameResult& result, const std::string& recording_dir,
                              const QDate& today) {
  const std::string day_path = day_dir_.empty()
                                   ? std::string()
                                   : (std::filesystem::path(day_dir_) / DayLogName(today)).string();
  const std::string recording_path =
      recording_dir.empty() ? std::string()
                            : (std::filesystem::path(recording_dir) / "alerts.csv").string();
  std::string error = Retarget(&day_, &day_failed_, day_path, result);
  const std::string recording_error =
      Retarget(&recording_, &recording_failed_, recording_path, result);
  if (error.empty()) error = recording_error;
  if (result.alert_changes.empty()) return error;
  using Sink = std::pair<std::unique_ptr<AlertLogFile>*, std::string*>;
  for (const Sink& s : {Sink{&day_, &day_failed_}, Sink{&recording_, &recording_failed_}}) {
    std::unique_ptr<AlertLogFile>* sink = s.first;
    std::string* failed = s.second;
    if (!*sink) continue;
    try {
      (*sink)->Append(result.alert_changes);
    } catch (const std::exception& e) {
      *failed = (*sink)->path();
      sink->reset();
      if (error.empty()) error = e.what();
    }
  }
  return error;
}

}  // namespace lookout::gui
