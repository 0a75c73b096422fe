// Live cameras end to end (issue 8): LiveStereoSource and `lookout record` against the loopback
// RTSP server, two 640x360 streams at 10 fps. What the product reports (pairing, fps, offset,
// recorded frames) is checked against what the server did: the frame code k in every image and
// the time the server pushed it (PushTime). Time limits are loose: CI machines are small.
#include "core/alert/alert.h"
#include "core/io/recording.h"
#include "core/live/live_stereo_source.h"
#include "core/pipeline/frame_analyzer.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/resources.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "live/demo_frames.h"
#include "live/frame_code.h"
#include "live/rtsp_test_server.h"
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace lookout::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr double kFps = 10.0;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
Clock::duration Duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

RtspTestServerOptions ServerOptions(double right_delay_s = 0.0) {
  RtspTestServerOptions options;
  options.left_frames = DemoFrames(25).first;
  options.right_frames = DemoFrames(25).second;
  options.fps = kFps;
  options.right_delay_s = right_delay_s;
  return options;
}

LiveOptions SourceOptions(const RtspTestServer& server) {
  LiveOptions options;
  options.left = server.Url(Side::kLeft);
  options.right = server.Url(Side::kRight);
  return options;
}

// One frame as Next() handed it over: when, which sides, and the codes they carry.
struct Got {
  Clock::time_point at;
  bool left = false, right = false;
  std::optional<uint32_t> left_code, right_code;
  bool Pair() const { return left && right; }
  bool LeftOnly() const { return left && !right; }
  bool SameFrame() const { return left_code && right_code && *left_code == *right_code; }
};

// Takes frames from a source on a thread of its own, as the display does, so that the source's
// small queue never overflows while the test drives the server.
class Collector {
 public:
  explicit Collector(LiveStereoSource* source) : thread_([this, source] { Run(source); }) {}
  ~Collector() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::vector<Got> Frames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
  }
  // The first frame after `from` that `want` accepts, waiting until `deadline`.
  std::optional<Got> WaitFor(const std::function<bool(const Got&)>& want, Clock::time_point from,
                             Clock::time_point deadline) const {
    while (true) {
      for (const Got& g : Frames()) {
        if (g.at >= from && want(g)) return g;
      }
      if (Clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(milliseconds(20));
    }
  }

 private:
  void Run(LiveStereoSource* source) {
    StereoFrame frame;
    while (!stop_) {
      if (!source->NextFor(&frame, milliseconds(100))) continue;
      Got g;
      g.at = Clock::now();
      g.left = !frame.left.empty();
      g.right = !frame.right.empty();
      if (g.left) g.left_code = ReadFrameCode(frame.left);
      if (g.right) g.right_code = ReadFrameCode(frame.right);
      std::lock_guard<std::mutex> lock(mutex_);
      frames_.push_back(g);
    }
  }

  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::vector<Got> frames_;
  std::thread thread_;  // last: starts once the members it uses exist
};

// Polls the source's status until `want` holds; the last status seen either way.
std::pair<bool, LiveStatus> WaitForStatus(const LiveStereoSource& source,
                                          const std::function<bool(const LiveStatus&)>& want,
                                          Clock::time_point deadline) {
  while (true) {
    const LiveStatus status = source.status();
    if (want(status)) return {true, status};
    if (Clock::now() > deadline) return {false, status};
    std::this_thread::sleep_for(milliseconds(20));
  }
}

// --- the CLI as a subprocess ---

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lookout_live_cameras_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `lookout ARGS...` with stdout and stderr going to files in `dir`.
struct Cli {
  pid_t pid = -1;
  fs::path out, err;
  std::string Out() const { return ReadText(out); }
  std::string Err() const { return ReadText(err); }
};

Cli SpawnLookout(const std::vector<std::string>& args, const fs::path& dir) {
  Cli cli;
  cli.out = dir / "stdout.txt";
  cli.err = dir / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, cli.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, cli.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<std::string> all = {LOOKOUT_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int error = posix_spawn(&cli.pid, LOOKOUT_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) cli.pid = -1;
  return cli;
}

// The wait status, or nullopt when the process still ran at the deadline (it is killed then).
std::optional<int> WaitExit(pid_t pid, double timeout_s) {
  const Clock::time_point deadline = Clock::now() + Duration(timeout_s);
  while (true) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    if (Clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return std::nullopt;
    }
    std::this_thread::sleep_for(milliseconds(50));
  }
}

std::string Describe(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// frames.csv data lines (the header left out), as the writer left them.
std::vector<std::string> FrameLines(const fs::path& dir) {
  std::ifstream in(dir / recording_files::kFrames);
  std::vector<std::string> lines;
  std::string line;
  for (bool header = true; std::getline(in, line); header = false) {
    if (!header && !line.empty()) lines.push_back(line);
  }
  return lines;
}

// --- LiveStereoSource ---

TEST(LiveStereoSourceRtsp, PairsTheSameFrameOfBothCameras) {
  RtspTestServer server(ServerOptions());
  LiveStereoSource source(SourceOptions(server));
  Collector collector(&source);
  const Clock::time_point start = Clock::now();
  const std::optional<Got> first =
      collector.WaitFor([](const Got& g) { return g.Pair(); }, start, start + Duration(15.0));
  ASSERT_TRUE(first.has_value()) << "no pair within 15 s";
  std::printf("first pair %.2f s after the start\n", Seconds(first->at - start));
  // The first second settles (the streams' start, the pairer's period estimate); then 3 s.
  const Clock::time_point settled = first->at + Duration(1.0);
  std::this_thread::sleep_until(settled + Duration(3.0));
  const LiveStatus status = source.status();
  collector.Stop();

  int pairs = 0, same = 0, unreadable = 0, early_pairs = 0, early_same = 0, max_behind = 0;
  std::vector<double> latency_ms;
  for (const Got& g : collector.Frames()) {
    if (g.at < settled) {
      early_pairs += g.Pair();
      early_same += g.SameFrame();
      continue;
    }
    EXPECT_TRUE(g.Pair()) << "a frame with one side empty while both cameras stream";
    if (!g.Pair()) continue;
    ++pairs;
    if (g.SameFrame()) ++same;
    if (!g.left_code || !g.right_code) ++unreadable;
    if (!g.left_code) continue;
    if (const auto pushed = server.PushTime(Side::kLeft, *g.left_code)) {
      latency_ms.push_back(Seconds(g.at - *pushed) * 1e3);
      max_behind = std::max(max_behind, server.PushedAfter(Side::kLeft, *g.left_code, g.at));
    }
  }
  const double same_share = pairs > 0 ? static_cast<double>(same) / pairs : 0.0;
  std::printf(
      "first second: %d pairs, %d of the same frame; then %d pairs in 3 s: %.1f %% of "
      "the same frame, %d with an unreadable code\n",
      early_pairs, early_same, pairs, 100.0 * same_share, unreadable);
  std::printf(
      "latency (Next() - left push): median %.1f ms, max %.1f ms over %zu pairs; up to %d "
      "frames behind the server\n",
      Median(latency_ms),
      latency_ms.empty() ? 0.0 : *std::max_element(latency_ms.begin(), latency_ms.end()),
      latency_ms.size(), max_behind);
  for (const CameraStatus& camera : status.cameras) {
    std::printf("%s: %s, %.1f fps, %lld frames, %lld reconnects\n", camera.name.c_str(),
                CameraStateName(camera.state), camera.fps, static_cast<long long>(camera.frames),
                static_cast<long long>(camera.reconnects));
    EXPECT_EQ(camera.state, CameraState::kStreaming) << camera.name << ": " << camera.error;
    EXPECT_NEAR(camera.fps, kFps, 0.1 * kFps) << camera.name;
    EXPECT_EQ(camera.reconnects, 0) << camera.name;
  }
  std::printf("pairing: offset %.1f ms, unpaired left %lld right %lld, dropped %lld\n",
              status.pairing.offset_s * 1e3, static_cast<long long>(status.pairing.unpaired[0]),
              static_cast<long long>(status.pairing.unpaired[1]),
              static_cast<long long>(status.dropped));
  EXPECT_GE(pairs, 20);  // 30 expected
  EXPECT_GE(same_share, 0.9);
  ASSERT_FALSE(latency_ms.empty());
  // Not a speed test: a pipeline that queues up instead of keeping the newest frame falls
  // behind by more frames than it holds (decoder, pairer, the collector's wait).
  EXPECT_LE(max_behind, 4);
}

struct OffsetRun {
  double measured_s = 0.0;  // status().pairing.offset_s
  double pushed_s = 0.0;    // what the server did: median right - left push time of one frame
  double same_share = 0.0;  // pairs of the same frame
  int pairs = 0;
};

// Streams for 3 s with the server delaying the right camera by `server_delay_s` and the source
// told it is `option_delay_s`.
OffsetRun MeasureOffset(double server_delay_s, double option_delay_s) {
  RtspTestServer server(ServerOptions(server_delay_s));
  LiveOptions options = SourceOptions(server);
  options.right_delay_s = option_delay_s;
  LiveStereoSource source(options);
  Collector collector(&source);
  const Clock::time_point start = Clock::now();
  const std::optional<Got> first =
      collector.WaitFor([](const Got& g) { return g.Pair(); }, start, start + Duration(15.0));
  OffsetRun run;
  if (!first) return run;
  const Clock::time_point settled = first->at + Duration(1.0);
  std::this_thread::sleep_until(settled + Duration(2.5));
  run.measured_s = source.status().pairing.offset_s;
  collector.Stop();
  std::vector<double> pushed;
  int same = 0;
  for (const Got& g : collector.Frames()) {
    if (g.at < settled || !g.Pair()) continue;
    ++run.pairs;
    if (!g.SameFrame()) continue;
    ++same;
    const auto l = server.PushTime(Side::kLeft, *g.left_code);
    const auto r = server.PushTime(Side::kRight, *g.right_code);
    if (l && r) pushed.push_back(Seconds(*r - *l));
  }
  run.pushed_s = Median(pushed);
  run.same_share = run.pairs > 0 ? static_cast<double>(same) / run.pairs : 0.0;
  return run;
}

TEST(LiveStereoSourceRtsp, MeasuresTheRightCamerasDelay) {
  const OffsetRun run = MeasureOffset(0.03, 0.0);
  std::printf(
      "server delay 30 ms (pushed %.1f ms apart): measured offset %.1f ms, error %+.1f ms; "
      "%d pairs, %.1f %% of the same frame\n",
      run.pushed_s * 1e3, run.measured_s * 1e3, (run.measured_s - run.pushed_s) * 1e3, run.pairs,
      100.0 * run.same_share);
  ASSERT_GE(run.pairs, 15);
  EXPECT_NEAR(run.measured_s, run.pushed_s, 0.5 / kFps);
  EXPECT_GE(run.same_share, 0.9);
}

TEST(LiveStereoSourceRtsp, RightDelayOptionRemovesTheOffset) {
  const OffsetRun run = MeasureOffset(0.03, 0.03);
  std::printf(
      "server delay 30 ms (pushed %.1f ms apart), right_delay_s 30 ms: measured offset "
      "%.1f ms (expected %.1f ms); %d pairs, %.1f %% of the same frame\n",
      run.pushed_s * 1e3, run.measured_s * 1e3, (run.pushed_s - 0.03) * 1e3, run.pairs,
      100.0 * run.same_share);
  ASSERT_GE(run.pairs, 15);
  EXPECT_NEAR(run.measured_s, run.pushed_s - 0.03, 0.5 / kFps);
  EXPECT_GE(run.same_share, 0.9);
}

// The right camera goes away mid-session and comes back.
void CheckReconnection(RtspTestServer::StopMode mode) {
  RtspTestServer server(ServerOptions());
  const LiveOptions options = SourceOptions(server);
  LiveStereoSource source(options);
  Collector collector(&source);
  const Clock::time_point start = Clock::now();
  const std::optional<Got> first =
      collector.WaitFor([](const Got& g) { return g.Pair(); }, start, start + Duration(15.0));
  ASSERT_TRUE(first.has_value()) << "no pair within 15 s";
  std::this_thread::sleep_until(first->at + Duration(1.5));

  const Clock::time_point stopped_at = Clock::now();
  server.StopMount(Side::kRight, mode);
  const Clock::time_point stopped_until = Clock::now();
  const Clock::time_point lost_deadline = stopped_at + Duration(options.lost_after_s + 1.0);
  // The state first (it changes before the left images go alone), then the images.
  const auto [lost, lost_status] = WaitForStatus(
      source, [](const LiveStatus& s) { return s.cameras[1].state == CameraState::kLost; },
      lost_deadline);
  const double lost_after_s = Seconds(Clock::now() - stopped_at);
  const std::optional<Got> single =
      collector.WaitFor([](const Got& g) { return g.LeftOnly(); }, stopped_at, lost_deadline);
  const CameraStatus& right_lost = lost_status.cameras[1];
  std::printf(
      "StopMount (returned after %.2f s): right %s after %.2f s: '%s', retry in %.1f s; first "
      "left-only frame after %.2f s (limit %.1f s)\n",
      Seconds(stopped_until - stopped_at), CameraStateName(right_lost.state), lost_after_s,
      right_lost.error.c_str(), right_lost.retry_in_s,
      single ? Seconds(single->at - stopped_at) : -1.0, options.lost_after_s + 1.0);
  EXPECT_TRUE(single.has_value()) << "no left image alone within lost_after_s + 1 s";
  EXPECT_TRUE(lost) << "right camera " << CameraStateName(right_lost.state);
  EXPECT_FALSE(right_lost.error.empty());

  // Left keeps coming while the right one is away: half a second more of it.
  std::this_thread::sleep_for(milliseconds(500));
  const LiveStatus before_restart = source.status();
  const Clock::time_point restarted_at = Clock::now();
  server.RestartMount(Side::kRight);
  const double retry_in_s = before_restart.cameras[1].retry_in_s;
  const std::optional<Got> resumed =
      collector.WaitFor([](const Got& g) { return g.Pair(); }, restarted_at,
                        restarted_at + Duration(retry_in_s + 5.0));
  ASSERT_TRUE(resumed.has_value())
      << "no pair within 5 s of the next retry (due in " << retry_in_s << " s)";
  // A few pairs more to check they are whole again.
  std::this_thread::sleep_until(resumed->at + Duration(1.0));
  const LiveStatus after = source.status();
  collector.Stop();
  std::printf(
      "RestartMount: retry was due in %.1f s, pairs resumed after %.2f s; right %s, "
      "%lld reconnects; left %lld reconnects\n",
      retry_in_s, Seconds(resumed->at - restarted_at), CameraStateName(after.cameras[1].state),
      static_cast<long long>(after.cameras[1].reconnects),
      static_cast<long long>(after.cameras[0].reconnects));
  EXPECT_EQ(after.cameras[1].reconnects, 1);
  EXPECT_EQ(after.cameras[1].state, CameraState::kStreaming);
  EXPECT_EQ(after.cameras[0].reconnects, 0);

  // The left images of the outage were delivered, in order and with no frame missing for long.
  int left_only = 0, max_gap = 0, pairs_after = 0, same_after = 0;
  std::optional<uint32_t> last_left;
  for (const Got& g : collector.Frames()) {
    if (g.LeftOnly() && g.at >= stopped_at && g.at < resumed->at) ++left_only;
    if (g.Pair() && g.at >= resumed->at) {
      ++pairs_after;
      if (g.SameFrame()) {
        ++same_after;
      } else {
        std::printf("  pair %.2f s after the restart: left frame %lld, right frame %lld\n",
                    Seconds(g.at - restarted_at),
                    g.left_code ? static_cast<long long>(*g.left_code) : -1LL,
                    g.right_code ? static_cast<long long>(*g.right_code) : -1LL);
      }
    }
    if (g.at < first->at || !g.left_code) continue;
    if (last_left) {
      EXPECT_GT(*g.left_code, *last_left) << "left frames out of order";
      max_gap = std::max(max_gap, static_cast<int>(*g.left_code - *last_left));
    }
    last_left = g.left_code;
  }
  std::printf(
      "%d left-only frames during the outage, largest left code step %d; after: %d pairs, "
      "%d of the same frame\n",
      left_only, max_gap, pairs_after, same_after);
  EXPECT_GE(left_only, 5);
  // Until the right camera counts as lost, left images wait for partners and are then dropped
  // as stale: a gap of up to lost_after_s, no more.
  EXPECT_LE(max_gap, options.lost_after_s * kFps + 3);
  EXPECT_GE(same_after, pairs_after * 9 / 10);
}

TEST(LiveStereoSourceRtsp, RightCameraEndsAndComesBack) {
  CheckReconnection(RtspTestServer::StopMode::kEndOfStream);
}

TEST(LiveStereoSourceRtsp, RightCameraCutOffAndComesBack) {
  CheckReconnection(RtspTestServer::StopMode::kCutOff);
}

TEST(LiveStereoSourceRtsp, WrongPathIsNamedAndRetried) {
  RtspTestServer server(ServerOptions());
  LiveOptions options = SourceOptions(server);
  options.right = "rtsp://127.0.0.1:" + std::to_string(server.port()) + "/nope";
  LiveStereoSource source(options);
  Collector collector(&source);
  const Clock::time_point start = Clock::now();
  const auto [lost, status] = WaitForStatus(
      source,
      [](const LiveStatus& s) {
        return s.cameras[1].state == CameraState::kLost && !s.cameras[1].error.empty();
      },
      start + Duration(15.0));
  const CameraStatus& right = status.cameras[1];
  std::printf("wrong path: %s after %.2f s: '%s', retry in %.2f s\n", CameraStateName(right.state),
              Seconds(Clock::now() - start), right.error.c_str(), right.retry_in_s);
  ASSERT_TRUE(lost);
  EXPECT_NE(right.error.find(options.right), std::string::npos) << right.error;
  EXPECT_GT(right.retry_in_s, 0.0);

  // It is retried: each failed attempt starts a longer wait, so retry_in_s jumps up.
  double last_retry_in_s = right.retry_in_s;
  int new_waits = 0;
  const Clock::time_point watch_until = Clock::now() + Duration(3.0);
  while (Clock::now() < watch_until) {
    std::this_thread::sleep_for(milliseconds(20));
    const CameraStatus now = source.status().cameras[1];
    EXPECT_NE(now.state, CameraState::kStreaming);
    if (now.retry_in_s > last_retry_in_s + 0.05) ++new_waits;
    last_retry_in_s = now.retry_in_s;
  }
  // The left camera is shown alone meanwhile.
  const std::optional<Got> left_alone =
      collector.WaitFor([](const Got& g) { return g.LeftOnly(); }, start, Clock::now());
  collector.Stop();
  std::printf("%d new retry waits in 3 s; left images shown alone: %s\n", new_waits,
              left_alone ? "yes" : "no");
  EXPECT_GE(new_waits, 1);
  EXPECT_TRUE(left_alone.has_value());
}

// --- alerts (issue 19) ---

OwnShipSetup LevelAttitude() {
  OwnShipSetup setup;
  setup.attitude = AttitudeFrom::kLevel;
  return setup;
}

// The whole pipeline on the RTSP pair; the right camera is cut off mid-stream: the camera-lost
// alarm must be raised within 3 s of the right camera's last image, measured on the frames'
// capture clock (the frame that raised it against the last frame that had a right image).
TEST(PipelineRtsp, CameraCutOffMidStreamRaisesCameraLostWithin3s) {
  RtspTestServer server(ServerOptions());
  Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  scenario.rig.camera.width_px = 640;
  scenario.rig.camera.height_px = 360;
  std::unique_ptr<FrameAnalyzer> analyzer = MakePipelineAnalyzer(
      ScenarioRig(scenario), nullptr, LiveOwnShip(LevelAttitude()), "demo rig");
  LiveStereoSource source(SourceOptions(server));
  int pairs = 0;
  bool cut = false;
  double last_right_s = NAN, alarm_s = NAN;
  const Clock::time_point give_up = Clock::now() + Duration(60.0);
  while (Clock::now() < give_up && std::isnan(alarm_s)) {
    StereoFrame frame;
    if (!source.NextFor(&frame, milliseconds(100))) continue;
    const FrameResult result = analyzer->Analyze(frame);
    if (!frame.right.empty()) {
      last_right_s = frame.right_time_s;
      ++pairs;
    }
    for (const AlertChange& c : result.alert_changes) {
      if (c.alert.key.identifier == static_cast<int>(AlertKind::kCameraLost) &&
          c.cause == "raised") {
        EXPECT_TRUE(cut) << "camera lost raised before the cut: " << c.alert.text;
        alarm_s = c.time_s;
        std::printf("raised: %s\n", c.alert.text.c_str());
      }
    }
    // Two seconds of pairs first (counted in frames, not clock time), then the cut.
    if (!cut && pairs >= 2 * static_cast<int>(kFps)) {
      server.StopMount(Side::kRight, RtspTestServer::StopMode::kCutOff);
      cut = true;
    }
  }
  ASSERT_TRUE(cut) << "fewer than " << 2 * kFps << " pairs arrived";
  ASSERT_FALSE(std::isnan(alarm_s)) << "no camera-lost alarm after the right camera was cut off";
  std::printf("camera-lost alarm %.2f s after the right camera's last image\n",
              alarm_s - last_right_s);
  EXPECT_LE(alarm_s - last_right_s, 3.0);
}

// --- lookout record ---

TEST(RecordCommandRtsp, RecordsTenSeconds) {
  RtspTestServer server(ServerOptions());
  const fs::path dir = TempDir("record");
  const fs::path recording = dir / "rec";
  const Cli cli = SpawnLookout({"record", server.Url(Side::kLeft), server.Url(Side::kRight), "-o",
                                recording.string(), "--duration-s", "10"},
                               dir);
  ASSERT_GT(cli.pid, 0);
  const std::optional<int> status = WaitExit(cli.pid, 45.0);
  ASSERT_TRUE(status.has_value()) << "still running after 45 s; stderr:\n" << cli.Err();
  const std::string out = cli.Out(), err = cli.Err();
  ASSERT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << Describe(*status) << "\nstderr:\n"
                                                               << err;
  std::printf("stdout:\n%s", out.c_str());

  RecordingReader reader(recording.string());
  for (const std::string& w : reader.warnings()) ADD_FAILURE() << "warning: " << w;
  EXPECT_EQ(reader.info().video_codec, "h264");
  const int64_t frames = reader.frame_count();
  std::smatch reported;
  ASSERT_TRUE(std::regex_search(out, reported, std::regex("recorded (\\d+) stereo pairs")));
  EXPECT_EQ(std::stoll(reported[1]), frames);

  // frames.csv: times from 0, increasing on both sides.
  const std::vector<std::string> lines = FrameLines(recording);
  EXPECT_EQ(static_cast<int64_t>(lines.size()), frames);
  double last_left = -1.0, last_right = -1.0, first_left = -1.0;
  for (const std::string& line : lines) {
    long long index = 0;
    double left = 0.0, right = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lld,%lf,%lf", &index, &left, &right), 3) << line;
    if (first_left < 0.0) first_left = left;
    EXPECT_GT(left, last_left) << line;
    EXPECT_GT(right, last_right) << line;
    last_left = left;
    last_right = right;
  }

  // The images: pairs of one frame, in the server's order.
  StereoFrame frame;
  int64_t read = 0, same = 0;
  std::optional<uint32_t> first_code, last_code;
  bool ordered = true;
  while (reader.ReadNext(&frame)) {
    ++read;
    const auto l = ReadFrameCode(frame.left), r = ReadFrameCode(frame.right);
    if (l && r && *l == *r) ++same;
    if (!l) continue;
    if (last_code && *l <= *last_code) ordered = false;
    if (!first_code) first_code = l;
    last_code = l;
  }
  const int64_t span = first_code && last_code ? *last_code - *first_code + 1 : 0;
  std::printf(
      "recording: %lld frames (%lld read), %.2f s of frames.csv time, %lld pairs of the "
      "same frame; server frames %lld..%lld: %lld of %lld pushed recorded\n",
      static_cast<long long>(frames), static_cast<long long>(read), last_left - first_left,
      static_cast<long long>(same), static_cast<long long>(first_code.value_or(0)),
      static_cast<long long>(last_code.value_or(0)), static_cast<long long>(frames),
      static_cast<long long>(span));
  EXPECT_NEAR(static_cast<double>(frames), 10.0 * kFps, 0.15 * 10.0 * kFps);
  EXPECT_EQ(read, frames);
  EXPECT_GE(same, frames * 9 / 10);
  EXPECT_TRUE(ordered);
  // Of the frames the server pushed during the recording, few went missing.
  EXPECT_GE(frames, span * 9 / 10);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RecordCommandRtsp, KilledRecordingStaysReadable) {
  RtspTestServer server(ServerOptions());
  const fs::path dir = TempDir("killed");
  const fs::path recording = dir / "rec";
  const Cli cli = SpawnLookout({"record", server.Url(Side::kLeft), server.Url(Side::kRight), "-o",
                                recording.string(), "--duration-s", "30"},
                               dir);
  ASSERT_GT(cli.pid, 0);
  // The recorder creates frames.csv with the recording, once the cameras delivered.
  const Clock::time_point spawned = Clock::now();
  while (!fs::exists(recording / recording_files::kFrames) &&
         Clock::now() < spawned + Duration(20.0)) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(recording / recording_files::kFrames))
      << "no recording after 20 s; stderr:\n"
      << cli.Err();
  const double started_s = Seconds(Clock::now() - spawned);
  std::this_thread::sleep_for(milliseconds(4000));
  const size_t lines_at_kill = FrameLines(recording).size();
  kill(cli.pid, SIGKILL);
  const std::optional<int> status = WaitExit(cli.pid, 10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFSIGNALED(*status)) << Describe(*status);

  std::unique_ptr<RecordingReader> reader;
  ASSERT_NO_THROW(reader = std::make_unique<RecordingReader>(recording.string()));
  std::string warnings;
  for (const std::string& w : reader->warnings()) warnings += "\n  " + w;
  StereoFrame frame;
  int64_t read = 0, with_code = 0;
  while (reader->ReadNext(&frame)) {
    ++read;
    EXPECT_FALSE(frame.left.empty() || frame.right.empty()) << "frame " << frame.index;
    if (ReadFrameCode(frame.left) && ReadFrameCode(frame.right)) ++with_code;
  }
  std::printf(
      "recording began %.1f s after the spawn, killed 4 s later with %zu lines in "
      "frames.csv: %lld frames readable (%lld read, %lld with both codes), index %s; "
      "warnings:%s\n",
      started_s, lines_at_kill, static_cast<long long>(reader->frame_count()),
      static_cast<long long>(read), static_cast<long long>(with_code),
      reader->IndexWasRebuilt() ? "rebuilt" : "kept", warnings.c_str());
  EXPECT_GE(reader->frame_count(), 25);
  // Everything frames.csv had listed at the kill is in the videos.
  EXPECT_GE(reader->frame_count(), static_cast<int64_t>(lines_at_kill));
  EXPECT_EQ(read, reader->frame_count());
  EXPECT_EQ(with_code, read);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RecordCommandRtsp, MissingDeviceFailsNamingIt) {
  ASSERT_FALSE(fs::exists("/dev/video98")) << "this machine has a /dev/video98";
  RtspTestServer server(ServerOptions());
  const fs::path dir = TempDir("nodevice");
  const Cli cli = SpawnLookout({"record", "v4l2:///dev/video98", server.Url(Side::kRight), "-o",
                                (dir / "rec").string(), "--connect-timeout-s", "3"},
                               dir);
  ASSERT_GT(cli.pid, 0);
  const Clock::time_point spawned = Clock::now();
  const std::optional<int> status = WaitExit(cli.pid, 30.0);
  ASSERT_TRUE(status.has_value()) << "still running after 30 s";
  const std::string err = cli.Err();
  std::printf("%s after %.1f s; stderr (last line): %s\n", Describe(*status).c_str(),
              Seconds(Clock::now() - spawned),
              err.substr(err.rfind('\n', err.size() - 2) + 1).c_str());
  ASSERT_TRUE(WIFEXITED(*status)) << Describe(*status);  // no crash
  EXPECT_NE(WEXITSTATUS(*status), 0);
  EXPECT_NE(err.find("/dev/video98"), std::string::npos) << err;
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace lookout::testing
