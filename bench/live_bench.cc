// Live cameras on loopback (issue 8): two RTSP streams from the test server, received by
// LiveStereoSource, optionally recorded by LiveRecorder. A plain program printing tables.
//   build/bench/live_bench [--seconds S] [--only TEXT] [--out DIR] [--keep]
// Per case: each camera's received fps; latency from the server's push of a frame to Next()
// handing it over (median, p95, max, by the frame code in the image); unpaired images and the
// pairing offset; CPU of this process (decode, pairing, recording: the server runs in a child
// process, rtsp_test_server_main, whose CPU is shown apart); with a recorder: frames written and
// dropped, MB/s and the writer's largest backlog.
#include "core/live/live_recorder.h"
#include "core/live/live_stereo_source.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "live/frame_code.h"
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace lookout {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
Clock::duration Duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

// --- the server, in a child process ---

// Runs rtsp_test_server_main and collects the push times it prints.
class ServerProcess {
 public:
  ServerProcess(int width, int height, double fps) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<std::string> args = {
        LOOKOUT_RTSP_SERVER_MAIN, "--width", std::to_string(width), "--height",
        std::to_string(height),   "--fps",   std::to_string(fps)};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int error =
        posix_spawn(&pid_, LOOKOUT_RTSP_SERVER_MAIN, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (error != 0) throw std::runtime_error(std::string("cannot run ") + LOOKOUT_RTSP_SERVER_MAIN);
    out_ = fdopen(fds[0], "r");
    reader_ = std::thread([this] { Read(); });
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(60), [this] { return port_ != 0 || ended_; });
    if (port_ == 0) throw std::runtime_error("the server process did not start");
  }
  ~ServerProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    reader_.join();
    fclose(out_);
  }

  pid_t pid() const { return pid_; }
  std::string Url(int side) const {
    return "rtsp://127.0.0.1:" + std::to_string(port_) + (side == 0 ? "/left" : "/right");
  }
  std::optional<Clock::time_point> PushTime(int side, uint32_t code) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = pushed_[side].find(code);
    if (it == pushed_[side].end()) return std::nullopt;
    return it->second;
  }
  // Frames the server pushed on `side` within [from, to]: what the cameras could receive.
  int64_t PushedBetween(int side, Clock::time_point from, Clock::time_point to) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::count_if(pushed_[side].begin(), pushed_[side].end(),
                         [&](const auto& p) { return p.second >= from && p.second <= to; });
  }
  // Waits (up to `timeout_s`) until the push of `code` on both sides was reported.
  void WaitForPush(uint32_t code, double timeout_s) const {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, Duration(timeout_s), [&] {
      return ended_ || (pushed_[0].count(code) > 0 && pushed_[1].count(code) > 0);
    });
  }

 private:
  void Read() {
    char line[128];
    while (fgets(line, sizeof(line), out_)) {
      int side = 0, port = 0;
      unsigned code = 0;
      long long ns = 0;
      std::lock_guard<std::mutex> lock(mutex_);
      if (std::sscanf(line, "push %d %u %lld", &side, &code, &ns) == 3 &&
          (side == 0 || side == 1)) {
        pushed_[side][code] = Clock::time_point(std::chrono::nanoseconds(ns));
      } else if (std::sscanf(line, "port %d", &port) == 1) {
        port_ = port;
      }
      changed_.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    changed_.notify_all();
  }

  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  int port_ = 0;
  bool ended_ = false;
  std::map<uint32_t, Clock::time_point> pushed_[2];
  std::thread reader_;
};

// --- CPU ---

double ProcessCpuS() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto s = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// utime + stime of /proc/PATH/stat, seconds; `name` gets the thread or process name.
double StatCpuS(const fs::path& stat, std::string* name = nullptr) {
  std::ifstream in(stat);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t open = text.find('('), close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos) return 0.0;
  if (name) *name = text.substr(open + 1, close - open - 1);
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  // Fields after the name start at 3 (state); utime and stime are 14 and 15.
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i >= 14) ticks += std::atof(field.c_str());
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// CPU seconds of this process's threads, by tid (name, seconds).
std::map<int, std::pair<std::string, double>> ThreadCpu() {
  std::map<int, std::pair<std::string, double>> threads;
  for (const auto& entry : fs::directory_iterator("/proc/self/task")) {
    std::string name;
    const double s = StatCpuS(entry.path() / "stat", &name);
    threads[std::atoi(entry.path().filename().c_str())] = {name, s};
  }
  return threads;
}

// Thread CPU over a window, summed by thread name (GStreamer names its threads after elements).
std::vector<std::pair<std::string, double>> ThreadCpuDiff(
    const std::map<int, std::pair<std::string, double>>& before,
    const std::map<int, std::pair<std::string, double>>& after) {
  std::map<std::string, double> by_name;
  for (const auto& [tid, thread] : after) {
    const auto it = before.find(tid);
    by_name[thread.first] += thread.second - (it == before.end() ? 0.0 : it->second.second);
  }
  std::vector<std::pair<std::string, double>> sorted(by_name.begin(), by_name.end());
  std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.second > b.second; });
  return sorted;
}

uint64_t DirBytes(const fs::path& dir) {
  uint64_t bytes = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_regular_file()) bytes += entry.file_size();
  }
  return bytes;
}

// --- one case ---

struct Case {
  int width, height;
  std::string codec;  // recorder's video codec; empty: receive only
};

struct Result {
  Case c;
  double window_s = 0.0;
  double fps[2] = {0, 0};
  double pushed_fps[2] = {0, 0};  // by the server, over the same window
  double latency_ms[2][3] = {};   // median, p95, max
  int64_t pairs = 0, same = 0, unreadable = 0;
  LiveStatus status;
  int64_t unpaired[2] = {0, 0};
  double cpu_cores = 0.0, server_cores = 0.0;
  std::vector<std::pair<std::string, double>> threads;
  double load_average = 0.0;  // of the machine over the last minute, at the end
  RecorderStatus recorder;
  int backlog_max = 0;
  double mb_per_s = 0.0, stop_s = 0.0;
  bool ok = false;
};

struct Received {
  Clock::time_point at;
  bool has[2] = {false, false};
  std::optional<uint32_t> code[2];
};

Result RunCase(const Case& c, const ServerProcess& server, double seconds, const fs::path& out,
               bool keep) {
  Result r;
  r.c = c;
  LiveOptions options;
  options.left = server.Url(0);
  options.right = server.Url(1);
  LiveStereoSource source(options);

  // Connect and settle for a second: the first frames queued during the RTSP handshake.
  StereoFrame frame;
  const Clock::time_point connect_deadline = Clock::now() + Duration(20.0);
  while (!(source.NextFor(&frame, std::chrono::milliseconds(100)) && !frame.left.empty() &&
           !frame.right.empty())) {
    if (Clock::now() > connect_deadline) {
      r.status = source.status();
      return r;
    }
  }
  const Clock::time_point settle_until = Clock::now() + Duration(1.0);
  while (Clock::now() < settle_until) source.NextFor(&frame, std::chrono::milliseconds(100));

  std::unique_ptr<LiveRecorder> recorder;
  const fs::path dir = out / (std::to_string(c.width) + "x" + std::to_string(c.height) + "_" +
                              (c.codec.empty() ? "receive" : c.codec));
  if (!c.codec.empty()) {
    fs::remove_all(dir);
    RecordingInfo info;
    info.source = "live_bench";
    info.fps = 10.0;
    info.width_px = c.width;
    info.height_px = c.height;
    info.video_codec = c.codec;
    recorder = std::make_unique<LiveRecorder>(dir.string(), info, "# live_bench\n");
  }

  const LiveStatus status0 = source.status();
  const auto threads0 = ThreadCpu();
  const double cpu0 = ProcessCpuS();
  const double server_cpu0 = StatCpuS("/proc/" + std::to_string(server.pid()) + "/stat");
  const Clock::time_point start = Clock::now();
  std::vector<Received> received;
  while (Clock::now() < start + Duration(seconds)) {
    if (!source.NextFor(&frame, std::chrono::milliseconds(100))) continue;
    Received got;
    got.at = Clock::now();
    got.has[0] = !frame.left.empty();
    got.has[1] = !frame.right.empty();
    if (got.has[0]) got.code[0] = testing::ReadFrameCode(frame.left);
    if (got.has[1]) got.code[1] = testing::ReadFrameCode(frame.right);
    received.push_back(got);
    if (recorder) {
      recorder->Submit(frame);
      r.backlog_max = std::max(r.backlog_max, recorder->status().backlog);
    }
  }
  const Clock::time_point end = Clock::now();
  r.window_s = Seconds(end - start);
  r.cpu_cores = (ProcessCpuS() - cpu0) / r.window_s;
  r.server_cores =
      (StatCpuS("/proc/" + std::to_string(server.pid()) + "/stat") - server_cpu0) / r.window_s;
  r.threads = ThreadCpuDiff(threads0, ThreadCpu());
  getloadavg(&r.load_average, 1);
  r.status = source.status();
  for (int s = 0; s < 2; ++s) {
    r.fps[s] = (r.status.cameras[s].frames - status0.cameras[s].frames) / r.window_s;
    r.unpaired[s] = r.status.pairing.unpaired[s] - status0.pairing.unpaired[s];
  }
  if (recorder) {
    const Clock::time_point stop_from = Clock::now();
    recorder->Stop();
    r.stop_s = Seconds(Clock::now() - stop_from);
    r.recorder = recorder->status();
    if (r.recorder.elapsed_s > 0.0) r.mb_per_s = DirBytes(dir) / 1e6 / r.recorder.elapsed_s;
    if (!keep) fs::remove_all(dir);
  }
  source.Stop();

  // Latency needs the server's push times, reported a little after the push.
  if (!received.empty() && received.back().code[0])
    server.WaitForPush(*received.back().code[0], 6.0);
  std::vector<double> latency[2];
  for (const Received& got : received) {
    if (got.has[0] && got.has[1]) {
      ++r.pairs;
      if (got.code[0] && got.code[1] && *got.code[0] == *got.code[1]) ++r.same;
    }
    for (int s = 0; s < 2; ++s) {
      if (got.has[s] && !got.code[s]) ++r.unreadable;
      if (!got.code[s]) continue;
      if (const auto pushed = server.PushTime(s, *got.code[s])) {
        latency[s].push_back(Seconds(got.at - *pushed) * 1e3);
      }
    }
  }
  for (int s = 0; s < 2; ++s) {
    r.pushed_fps[s] = server.PushedBetween(s, start, end) / r.window_s;
    r.latency_ms[s][0] = Percentile(latency[s], 0.5);
    r.latency_ms[s][1] = Percentile(latency[s], 0.95);
    r.latency_ms[s][2] =
        latency[s].empty() ? 0.0 : *std::max_element(latency[s].begin(), latency[s].end());
  }
  r.ok = true;
  return r;
}

std::string Title(const Case& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + ", " +
         (c.codec.empty() ? std::string("receive only") : "recording " + c.codec);
}

void Print(const Result& r) {
  std::printf("\n== 2 x %s, %.1f s ==\n", Title(r.c).c_str(), r.window_s);
  if (!r.ok) {
    std::printf("  no pair within 20 s: %s | %s\n", r.status.cameras[0].error.c_str(),
                r.status.cameras[1].error.c_str());
    return;
  }
  std::printf(
      "  camera  state      pushed fps  fps    latency ms: median    p95    max   unpaired  "
      "reconnects\n");
  for (int s = 0; s < 2; ++s) {
    const CameraStatus& camera = r.status.cameras[s];
    std::printf("  %-6s  %-9s  %10.2f  %5.2f  %18.1f %6.1f %6.1f  %8lld  %10lld\n",
                camera.name.c_str(), CameraStateName(camera.state), r.pushed_fps[s], r.fps[s],
                r.latency_ms[s][0], r.latency_ms[s][1], r.latency_ms[s][2],
                static_cast<long long>(r.unpaired[s]), static_cast<long long>(camera.reconnects));
  }
  const PairingStats& p = r.status.pairing;
  std::printf(
      "  pairs %lld (%.2f/s), same frame %.1f %%, unreadable codes %lld; "
      "offset %.1f ms (spread %.1f ms, tolerance %.1f ms); dropped before Next() %lld\n",
      static_cast<long long>(r.pairs), r.pairs / r.window_s,
      r.pairs ? 100.0 * r.same / r.pairs : 0.0, static_cast<long long>(r.unreadable),
      p.offset_s * 1e3, p.offset_spread_s * 1e3, p.tolerance_s * 1e3,
      static_cast<long long>(r.status.dropped));
  std::printf(
      "  CPU: this process %.2f cores; server process (encoding) %.2f cores; machine load "
      "average %.1f\n",
      r.cpu_cores, r.server_cores, r.load_average);
  std::printf("  threads (cores):");
  for (size_t i = 0; i < r.threads.size() && i < 8; ++i) {
    if (r.threads[i].second / r.window_s < 0.005) break;
    std::printf(" %s %.2f%s", r.threads[i].first.c_str(), r.threads[i].second / r.window_s,
                i + 1 < r.threads.size() ? "," : "");
  }
  std::printf("\n");
  if (!r.c.codec.empty()) {
    std::printf(
        "  recorder  written  dropped  single  backlog max  MB/s   stop s  stopped because\n");
    std::printf("  %-8s  %7lld  %7lld  %6lld  %11d  %5.1f  %6.2f  %s\n", r.c.codec.c_str(),
                static_cast<long long>(r.recorder.frames_written),
                static_cast<long long>(r.recorder.frames_dropped),
                static_cast<long long>(r.recorder.single_frames), r.backlog_max, r.mb_per_s,
                r.stop_s,
                r.recorder.stopped_because.empty() ? "-" : r.recorder.stopped_because.c_str());
  }
  std::fflush(stdout);
}

void PrintSummary(const std::vector<Result>& results) {
  std::printf("\n== summary ==\n");
  std::printf(
      "  case                           fps L/R      lat med/p95 ms L  unpaired L/R  "
      "same %%  offset ms  cpu  srv   load  written dropped  MB/s\n");
  for (const Result& r : results) {
    std::printf(
        "  %-29s  %5.2f/%5.2f  %6.1f/%6.1f     %5lld/%-5lld  %6.1f  %9.1f  %4.2f %4.2f %5.1f",
        Title(r.c).c_str(), r.fps[0], r.fps[1], r.latency_ms[0][0], r.latency_ms[0][1],
        static_cast<long long>(r.unpaired[0]), static_cast<long long>(r.unpaired[1]),
        r.pairs ? 100.0 * r.same / r.pairs : 0.0, r.status.pairing.offset_s * 1e3, r.cpu_cores,
        r.server_cores, r.load_average);
    if (r.c.codec.empty()) {
      std::printf("        -       -     -\n");
    } else {
      std::printf("  %7lld %7lld %5.1f\n", static_cast<long long>(r.recorder.frames_written),
                  static_cast<long long>(r.recorder.frames_dropped), r.mb_per_s);
    }
  }
}

}  // namespace
}  // namespace lookout

int main(int argc, char** argv) {
  double seconds = 15.0;
  std::string only;
  std::string out = (std::filesystem::temp_directory_path() / "lookout_live_bench").string();
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc)
      seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out = argv[++i];
    else if (!std::strcmp(argv[i], "--keep"))
      keep = true;
    else {
      std::fprintf(stderr, "usage: live_bench [--seconds S] [--only TEXT] [--out DIR] [--keep]\n");
      return 2;
    }
  }
  std::string command;
  for (int i = 0; i < argc; ++i) command += std::string(i ? " " : "") + argv[i];
  std::printf("reproduce: %s\n", command.c_str());
  std::printf(
      "two streams at 10 fps from %s on 127.0.0.1 (H.264, x264 zerolatency); "
      "recordings in %s\n",
      LOOKOUT_RTSP_SERVER_MAIN, out.c_str());
  std::printf(
      "threads: rtpjitterbuffer is GStreamer's streaming thread (depayload, decode, "
      "convert; libav's decoder threads inherit its name); live_bench is this program's\n"
      "threads: Next(), and the recorder's writer with its encoder threads\n");

  using lookout::Case;
  const std::vector<std::pair<cv::Size, std::vector<std::string>>> sizes = {
      {{1920, 1080}, {"", "h264", "utvideo"}}, {{720, 480}, {"", "h264", "utvideo", "ffv1"}}};
  std::vector<lookout::Result> results;
  for (const auto& [size, codecs] : sizes) {
    std::vector<Case> cases;
    for (const std::string& codec : codecs) {
      const Case c{size.width, size.height, codec};
      if (only.empty() || lookout::Title(c).find(only) != std::string::npos) cases.push_back(c);
    }
    if (cases.empty()) continue;
    lookout::ServerProcess server(size.width, size.height, 10.0);
    for (const Case& c : cases) {
      results.push_back(lookout::RunCase(c, server, seconds, out, keep));
      lookout::Print(results.back());
    }
  }
  lookout::PrintSummary(results);
  return 0;
}
