#pragma once

#include "core/alert/alert_log.h"
#include "core/pipeline/frame_result.h"

#include <memory>
#include <string>

#include <QDate>

namespace lookout::gui {

// The alert log of a live watch (issue 19): every alert change goes to the day's log in
// `day_dir` (alerts-yyyy-MM-dd.csv, QStandardPaths' AppDataLocation in the application) and,
// while recording, also to alerts.csv in the recording. A log opened in the middle of a watch
// first gets the alerts already standing, with the cause "standing", so each file tells the
// whole story. Used on the processing thread only; plain C++ and QtCore.
class LiveAlertLog {
 public:
  explicit LiveAlertLog(std::string day_dir) : day_dir_(std::move(day_dir)) {}

  // Logs `result`'s alert changes; `recording_dir` is the recording in progress (empty:
  // none), `today` the local date. Returns what failed (once per file), else empty; a log that
  // fails is not tried again until its file changes.
  std::string Log(const FrameResult& result, const std::string& recording_dir, const QDate& today);
  std::string day_log_path() const { return day_ ? day_->path() : std::string(); }
  std::string recording_log_path() const { return recording_ ? recording_->path() : std::string(); }

 private:
  // Points `sink` at `path` (nothing for an empty path); returns an error message.
  std::string Retarget(std::unique_ptr<AlertLogFile>* sink, std::string* failed_path,
                       const std::string& path, const FrameResult& result);

  std::string day_dir_;
  std::unique_ptr<AlertLogFile> day_;
  std::unique_ptr<AlertLogFile> recording_;
  std::string day_failed_, recording_failed_;  // a path that failed, not tried again
};

// The day's log file name: "alerts-2024-05-31.csv".
std::string DayLogName(const QDate& day);

}  // namespace lookout::gui
