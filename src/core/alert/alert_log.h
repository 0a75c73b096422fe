#pragma once

#include "core/alert/alert_manager.h"

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace lookout {

// The alert log, alerts.csv: one row per change of an alert's state, appended as it happens
// (time_s,alert_id,instance,priority,category,state,cause,text).
void WriteAlertLogHeader(std::ostream& out);
void WriteAlertLogRow(std::ostream& out, const AlertChange& change);

// An alert log file appended to as alerts change (a live watch: the recording's alerts.csv,
// or the day's log). Opening an existing log appends to it; a new or empty file gets the
// header first. Each row is flushed as written, so a crash loses nothing logged.
class AlertLogFile {
 public:
  // Throws lookout::Error naming the file when it cannot be opened for appending.
  explicit AlertLogFile(std::string path);
  // Appends `changes` in order; throws lookout::Error naming the file when the write fails
  // (a full disk).
  void Append(const std::vector<AlertChange>& changes);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

// Reads a log written by WriteAlertLogRow. Throws lookout::Error naming the file, line and
// field when it is malformed.
std::vector<AlertChange> ReadAlertLog(const std::string& path);

}  // namespace lookout
