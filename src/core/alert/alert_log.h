#pragma once

#include "core/alert/alert_manager.h"

#include <ostream>
#include <string>
#include <vector>

namespace lookout {

// The alert log, alerts.csv: one row per change of an alert's state, appended as it happens
// (time_s,alert_id,instance,priority,category,state,cause,text).
void WriteAlertLogHeader(std::ostream& out);
void WriteAlertLogRow(std::ostream& out, const AlertChange& change);

// Reads a log written by WriteAlertLogRow. Throws lookout::Error naming the file, line and
// field when it is malformed.
std::vector<AlertChange> ReadAlertLog(const std::string& path);

}  // namespace lookout
