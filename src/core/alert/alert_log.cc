#include "core/alert/alert_log.h"

#include "core/util/check.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

namespace lookout {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      field += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

template <typename Enum>
Enum ByName(const std::string& name, int count, const char* (*name_of)(Enum),
            const std::string& where) {
  for (int i = 0; i < count; ++i) {
    if (name == name_of(static_cast<Enum>(i))) return static_cast<Enum>(i);
  }
  throw Error(where + ": unknown value '" + name + "'");
}

}  // namespace

void WriteAlertLogHeader(std::ostream& out) {
  out << "time_s,alert_id,instance,priority,category,state,cause,text\n";
}

void WriteAlertLogRow(std::ostream& out, const AlertChange& c) {
  std::string text;
  for (char ch : c.alert.text) text += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  out << c.time_s << ',' << c.alert.key.identifier << ',' << c.alert.key.instance << ','
      << AlertPriorityName(c.alert.priority) << ','
      << (c.alert.category == AlertCategory::kA ? 'A' : 'B') << ',' << AlertStateName(c.alert.state)
      << ',' << c.cause << ",\"" << text << "\"\n";
  out.flush();  // the log survives a crash up to its last change
}

AlertLogFile::AlertLogFile(std::string path) : path_(std::move(path)) {
  std::error_code error;
  const bool fresh = !std::filesystem::exists(path_, error) ||
                     std::filesystem::file_size(path_, error) == 0 || error;
  out_.open(path_, std::ios::app);
  LOOKOUT_CHECK(out_) << path_ << ": cannot append to the alert log";
  if (fresh) WriteAlertLogHeader(out_);
  out_.flush();
  LOOKOUT_CHECK(out_) << path_ << ": cannot write the alert log (disk full?)";
}

void AlertLogFile::Append(const std::vector<AlertChange>& changes) {
  for (const AlertChange& change : changes) WriteAlertLogRow(out_, change);
  LOOKOUT_CHECK(out_) << path_ << ": cannot write the alert log (disk full?)";
}

std::vector<AlertChange> ReadAlertLog(const std::string& path) {
  std::ifstream in(path);
  LOOKOUT_CHECK(in) << path << ": cannot read the alert log";
  std::string line;
  std::getline(in, line);
  LOOKOUT_CHECK(line.rfind("time_s,alert_id,instance", 0) == 0)
      << path << ": line 1 is not the alert log's header";
  std::vector<AlertChange> changes;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> f = SplitCsv(line);
    LOOKOUT_CHECK(f.size() == 8) << where << ": " << f.size() << " fields, the log has 8";
    AlertChange c;
    try {
      c.time_s = std::stod(f[0]);
      c.alert.key = {std::stoi(f[1]), std::stoi(f[2])};
    } catch (const std::exception&) {
      throw Error(where + ": time_s, alert_id or instance is not a number");
    }
    c.alert.priority = ByName(f[3], 3, AlertPriorityName, where + ": priority");
    LOOKOUT_CHECK(f[4] == "A" || f[4] == "B") << where << ": category '" << f[4] << "'";
    c.alert.category = f[4] == "A" ? AlertCategory::kA : AlertCategory::kB;
    c.alert.state = ByName(f[5], 5, AlertStateName, where + ": state");
    c.cause = f[6];
    c.alert.text = f[7];
    c.alert.changed_s = c.time_s;
    changes.push_back(c);
  }
  return changes;
}

}  // namespace lookout
