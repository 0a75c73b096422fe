#pragma once

#include "core/live/live_recorder.h"
#include "core/live/live_stereo_source.h"

#include <fstream>
#include <string>
#include <vector>

namespace lookout {

// Latency percentiles of processed frames: from the capture of a pair's later image to the end
// of its processing, on the live clock.
struct LatencySummary {
  int64_t frames = 0;
  double p50_ms = 0.0, p99_ms = 0.0, p999_ms = 0.0, max_ms = 0.0;
};

LatencySummary SummariseLatencies(std::vector<double> latencies_s);

// The health log of a long watch (`lookout watch --health FILE`, scripts/soak.sh): every
// interval a CSV row with the memory, descriptors and threads the process holds, the frames
// processed, dropped and recorded, and the interval's latency percentiles. A watch that runs a
// whole watch shows here whether anything grows with time.
class HealthLog {
 public:
  HealthLog(const std::string& path, double interval_s);

  void AddFrame(double latency_s);
  // Whether a row is due: the interval has passed since the last one (or since the start).
  bool Due(double time_s) const { return time_s - last_row_s_ >= interval_s_; }
  void WriteRow(double time_s, const LiveStatus& live, const RecorderStatus* recording);
  LatencySummary Overall() const { return SummariseLatencies(all_s_); }

 private:
  std::string path_;
  double interval_s_;
  std::ofstream out_;
  double last_row_s_ = 0.0;
  std::vector<double> all_s_, window_s_;
};

}  // namespace lookout
