#include "cli/health_log.h"

#include "core/util/check.h"
#include "core/util/process_resources.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookout {

LatencySummary SummariseLatencies(std::vector<double> latencies_s) {
  LatencySummary s;
  s.frames = static_cast<int64_t>(latencies_s.size());
  if (latencies_s.empty()) return s;
  std::sort(latencies_s.begin(), latencies_s.end());
  const auto at = [&](double q) {
    const size_t i = static_cast<size_t>(std::ceil(q * latencies_s.size())) - 1;
    return 1e3 * latencies_s[std::min(i, latencies_s.size() - 1)];
  };
  s.p50_ms = at(0.5);
  s.p99_ms = at(0.99);
  s.p999_ms = at(0.999);
  s.max_ms = 1e3 * latencies_s.back();
  return s;
}

HealthLog::HealthLog(const std::string& path, double interval_s)
    : path_(path), interval_s_(interval_s), out_(path) {
  LOOKOUT_CHECK(interval_s > 0.0) << "--health-interval-s must be positive, got " << interval_s;
  LOOKOUT_CHECK(out_) << path << ": cannot write the health log";
  out_ << "time_s,rss_mib,open_fds,threads,frames,dropped,single_frames,recorded,"
          "record_dropped,latency_p50_ms,latency_p99_ms,latency_p999_ms,latency_max_ms\n";
}

void HealthLog::AddFrame(double latency_s) {
  all_s_.push_back(latency_s);
  window_s_.push_back(latency_s);
}

void HealthLog::WriteRow(double time_s, const LiveStatus& live, const RecorderStatus* recording) {
  const ProcessResources r = ReadProcessResources();
  const LatencySummary window = SummariseLatencies(window_s_);
  char row[320];
  std::snprintf(row, sizeof(row), "%.1f,%.1f,%d,%d,%lld,%lld,%lld,%lld,%lld,%.1f,%.1f,%.1f,%.1f\n",
                time_s, r.rss_mib, r.open_fds, r.threads, static_cast<long long>(all_s_.size()),
                static_cast<long long>(live.dropped), static_cast<long long>(live.single_frames),
                static_cast<long long>(recording ? recording->frames_written : 0),
                static_cast<long long>(recording ? recording->frames_dropped : 0), window.p50_ms,
                window.p99_ms, window.p999_ms, window.max_ms);
  out_ << row << std::flush;
  LOOKOUT_CHECK(out_) << path_ << ": write failed (disk full?)";
  window_s_.clear();
  last_row_s_ = time_s;
}

}  // namespace lookout
