// The soak's short version (issue 25; scripts/soak.sh runs the hour). Its own binary, run
// alone: two file cameras on the live clock starve beside tests processing flat out.
#include <cstdio>
#include <string>
#include <vector>

#include "cli_run.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using lookout::testing::CliRun;
using lookout::testing::Lookout;
using lookout::testing::TempDir;
namespace fs = std::filesystem;

// Two minutes of two file cameras looping an 8 s scene, processed and recorded, with a health row
// every 5 s. After the first 30 s (buffers, the encoder, the allocator's arenas) nothing may grow:
// descriptors and threads stay as they are, memory within 5 %. Sizes and counts, not times.
TEST(Soak, WatchWithRecordingHoldsItsMemoryDescriptorsAndThreads) {
  const fs::path dir = TempDir("soak");
  std::ofstream(dir / "s.yaml")
      << "duration_s: 8\nfps: 10\nrig: {camera: {width_px: 480, height_px: 320, hfov_deg: 30}}\n"
         "own_ship: {speed_kn: 0}\n"
         "targets: [{name: crossing, type: cargo, length_m: 100, start: {x_m: -200, z_m: 900},"
         " course_deg: 90, speed_kn: 12}]\n";
  ASSERT_EQ(Lookout("sim " + (dir / "s.yaml").string() + " -o " + (dir / "rec").string()).exit_code,
            0);
  const CliRun watched =
      Lookout("watch file:" + (dir / "rec" / "left.mkv").string() +
              " file:" + (dir / "rec" / "right.mkv").string() + " --rig " +
              (dir / "rec" / "calibration.yaml").string() + " --duration-s 120 --record " +
              (dir / "live").string() + " --health " + (dir / "health.csv").string() +
              " --health-interval-s 5 --json");
  ASSERT_EQ(watched.exit_code, 0) << watched.err;
  std::ifstream health(dir / "health.csv");
  std::string line;
  std::getline(health, line);
  ASSERT_EQ(line.rfind("time_s,rss_mib,open_fds,threads,frames,", 0), 0u) << line;
  struct Row {
    double time_s, rss_mib;
    int fds, threads;
    long frames, recorded;
  };
  std::vector<Row> rows;
  while (std::getline(health, line)) {
    Row r{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%d,%d,%ld,%*d,%*d,%ld", &r.time_s, &r.rss_mib,
                          &r.fds, &r.threads, &r.frames, &r.recorded),
              6)
        << line;
    if (r.time_s >= 30.0) rows.push_back(r);
  }
  ASSERT_GE(rows.size(), 15u);
  const Row& warm = rows.front();
  for (const Row& r : rows) {
    std::printf("%6.1f s: %.1f MiB, %d descriptors, %d threads, %ld frames, %ld recorded\n",
                r.time_s, r.rss_mib, r.fds, r.threads, r.frames, r.recorded);
    EXPECT_LE(r.fds, warm.fds) << "at " << r.time_s << " s";
    EXPECT_LE(r.threads, warm.threads) << "at " << r.time_s << " s";
    EXPECT_LE(r.rss_mib, 1.05 * warm.rss_mib) << "at " << r.time_s << " s";
  }
  // The watch went on processing and recording to the end.
  EXPECT_GT(rows.back().frames, warm.frames);
  EXPECT_GT(rows.back().recorded, warm.recorded);
  const nlohmann::json watch = nlohmann::json::parse(watched.out);
  EXPECT_EQ(watch["failed_frames"], 0);
  EXPECT_GT(watch["latency_ms"]["p50"].get<double>(), 0.0);
}

}  // namespace
