// The loopback RTSP test server, seen by the client the live camera source will use: OpenCV's
// GStreamer backend with rtspsrc. Checks the frame code, latency, the right camera's deliberate
// delay and a camera that loses power and comes back.
#include "live/rtsp_test_server.h"

#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/check.h"
#include "core/util/resources.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>
#include <thread>
#include <vector>

#include "live/demo_frames.h"
#include "live/frame_code.h"
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace lookout::testing {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// A quick stand-in for a sea view where the simulator is not needed: sky gradient, darker sea
// and a hull with a superstructure on the horizon.
cv::Mat SeaAndSky(cv::Size size) {
  cv::Mat image(size, CV_8UC3);
  const int horizon = size.height * 2 / 5;
  for (int y = 0; y < size.height; ++y) {
    const double t = static_cast<double>(y) / size.height;
    const cv::Scalar colour = y < horizon ? cv::Scalar(230 - 60 * t, 190 - 40 * t, 150 - 40 * t)
                                          : cv::Scalar(110 - 50 * t, 80 - 40 * t, 40 - 20 * t);
    image.row(y).setTo(colour);
  }
  const int w = size.width / 6, x = size.width / 2;
  cv::rectangle(image, cv::Rect(x, horizon - w / 8, w, w / 8), cv::Scalar(40, 40, 50), cv::FILLED);
  cv::rectangle(image, cv::Rect(x + w / 2, horizon - w / 4, w / 5, w / 8),
                cv::Scalar(220, 225, 225), cv::FILLED);
  return image;
}

RtspTestServerOptions DemoOptions() {
  RtspTestServerOptions options;
  options.left_frames = DemoFrames(20).first;
  options.right_frames = DemoFrames(20).second;
  return options;
}

// The pipeline a live source would open; drop=true keeps only the newest frames, as it must.
std::string CapturePipeline(const std::string& url, bool tcp = false) {
  return "rtspsrc location=" + url + " latency=0" + (tcp ? " protocols=tcp" : "") +
         " ! decodebin ! videoconvert ! video/x-raw,format=BGR ! "
         "appsink sync=false max-buffers=2 drop=true";
}

struct Received {
  uint32_t code;
  Clock::time_point time;
};

// What one client saw: the codes read, frames without a readable code, and when read() failed.
struct ReadLog {
  bool opened = false;
  Clock::time_point opened_at;  // when the open returned
  std::vector<Received> frames;
  int unreadable = 0;
  std::optional<Clock::time_point> failed_at;
};

// Opens `pipeline` and reads for `read_s` from then or until read() fails, on its own thread as the
// live source will. read() blocks for as long as a stream is silent, so a reader that overstays is
// abandoned (detached, owning its capture) rather than joined: the test fails instead of hanging.
class Reader {
 public:
  Reader(const std::string& pipeline, double read_s) {
    std::packaged_task<ReadLog()> task([pipeline, read_s] {
      ReadLog log;
      cv::VideoCapture capture(pipeline, cv::CAP_GSTREAMER);
      log.opened = capture.isOpened();
      log.opened_at = Clock::now();
      const Clock::time_point deadline = log.opened_at + Seconds(read_s);
      cv::Mat image;
      while (log.opened && Clock::now() < deadline) {
        if (!capture.read(image) || image.empty()) {
          log.failed_at = Clock::now();
          break;
        }
        const Clock::time_point now = Clock::now();
        if (const auto code = ReadFrameCode(image)) {
          log.frames.push_back({*code, now});
        } else {
          ++log.unreadable;
        }
      }
      return log;
    });
    result_ = task.get_future();
    thread_ = std::thread(std::move(task));
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() {
    if (thread_.joinable()) thread_.detach();
  }

  // The log, or nullopt when the reader is still busy at `until`.
  std::optional<ReadLog> Wait(Clock::time_point until) {
    if (result_.wait_until(until) != std::future_status::ready) return std::nullopt;
    thread_.join();
    return result_.get();
  }

 private:
  std::future<ReadLog> result_;
  std::thread thread_;
};

Clock::time_point In(double seconds) { return Clock::now() + Seconds(seconds); }

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Latency of each received frame against the server's push time, ms. Frames pushed before the
// client's open() returned waited in its pipeline during the RTSP handshake and preroll; they
// are counted apart (`startup`), as a live source would drop them anyway.
// The frame rate is over the same steady frames.
// Latency is printed in milliseconds but asserted in frames: how many newer frames the server
// had pushed when each one arrived (PushedAfter).
struct Latency {
  double median_ms = 0.0;
  double max_ms = 0.0;
  int max_frames_behind = 0;
  int count = 0;
  double fps = 0.0;
  double startup_max_ms = 0.0;
  int startup_max_frames_behind = 0;
  int startup_count = 0;
};

Latency MeasureLatency(const RtspTestServer& server, Side side, const ReadLog& log) {
  Latency latency;
  std::vector<double> steady;
  std::vector<Clock::time_point> steady_times;
  for (const Received& r : log.frames) {
    const auto pushed = server.PushTime(side, r.code);
    if (!pushed) continue;
    const double ms = Ms(r.time - *pushed);
    const int behind = server.PushedAfter(side, r.code, r.time);
    if (*pushed < log.opened_at) {
      latency.startup_max_ms = std::max(latency.startup_max_ms, ms);
      latency.startup_max_frames_behind = std::max(latency.startup_max_frames_behind, behind);
      ++latency.startup_count;
    } else {
      latency.max_frames_behind = std::max(latency.max_frames_behind, behind);
      steady.push_back(ms);
      steady_times.push_back(r.time);
    }
  }
  latency.count = static_cast<int>(steady.size());
  if (steady.size() >= 2) {
    latency.median_ms = Median(steady);
    latency.max_ms = *std::max_element(steady.begin(), steady.end());
    latency.fps = (steady.size() - 1) / (Ms(steady_times.back() - steady_times.front()) / 1000.0);
  }
  return latency;
}

int DistinctCodes(const ReadLog& log) {
  std::vector<uint32_t> codes;
  for (const Received& r : log.frames) codes.push_back(r.code);
  std::sort(codes.begin(), codes.end());
  return static_cast<int>(std::unique(codes.begin(), codes.end()) - codes.begin());
}

bool Increasing(const ReadLog& log) {
  for (size_t i = 1; i < log.frames.size(); ++i) {
    if (log.frames[i].code <= log.frames[i - 1].code) return false;
  }
  return true;
}

// Both cameras read at once for `seconds`; an empty log where a reader hung.
std::pair<ReadLog, ReadLog> ReadBoth(const RtspTestServer& server, double seconds) {
  Reader left(CapturePipeline(server.Url(Side::kLeft)), seconds);
  Reader right(CapturePipeline(server.Url(Side::kRight)), seconds);
  const Clock::time_point give_up = In(seconds + 10.0);
  return {left.Wait(give_up).value_or(ReadLog{}), right.Wait(give_up).value_or(ReadLog{})};
}

TEST(FrameCode, RoundTripOnRawImages) {
  cv::RNG rng(5);
  for (const cv::Size size : {cv::Size(640, 360), cv::Size(1280, 720), cv::Size(1920, 1080)}) {
    cv::Mat image(size, CV_8UC3);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    for (const uint32_t code : {0u, 1u, 0x5A5A5Au, 0xABCDEFu, 0xFFFFFFu, 1234567u}) {
      StampFrameCode(&image, code);
      EXPECT_EQ(ReadFrameCode(image), code) << size << " code " << code;
    }
  }
  // Only the low 24 bits are drawn.
  cv::Mat image(360, 640, CV_8UC3, cv::Scalar(90, 120, 150));
  StampFrameCode(&image, 0x1000005u);
  EXPECT_EQ(ReadFrameCode(image), 5u);
}

TEST(FrameCode, NoCodeWhereNoneWasDrawn) {
  EXPECT_EQ(ReadFrameCode(SeaAndSky({640, 360})), std::nullopt);
  EXPECT_EQ(ReadFrameCode(cv::Mat(360, 640, CV_8UC3, cv::Scalar::all(0))), std::nullopt);
  EXPECT_EQ(ReadFrameCode(cv::Mat(360, 640, CV_8UC3, cv::Scalar::all(255))), std::nullopt);
  EXPECT_EQ(ReadFrameCode(cv::Mat(20, 20, CV_8UC3, cv::Scalar::all(0))), std::nullopt);
  // One data block flipped: the parity catches it.
  cv::Mat image = SeaAndSky({640, 360});
  StampFrameCode(&image, 0x123456u);
  cv::Mat block = image(cv::Rect(16 * 5, 16, 16, 16));
  cv::bitwise_not(block, block);
  EXPECT_EQ(ReadFrameCode(image), std::nullopt);
}

TEST(FrameCode, SurvivesJpegQuality50) {
  for (const cv::Size size : {cv::Size(640, 360), cv::Size(1920, 1080)}) {
    cv::Mat image = SeaAndSky(size);
    for (const uint32_t code : {7u, 0x9C3A51u, 0xFFFFFEu}) {
      StampFrameCode(&image, code);
      std::vector<uchar> jpeg;
      ASSERT_TRUE(cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 50}));
      EXPECT_EQ(ReadFrameCode(cv::imdecode(jpeg, cv::IMREAD_COLOR)), code) << size;
    }
  }
}

TEST(RtspTestServer, BothCamerasStreamWithLowLatency) {
  RtspTestServer server(DemoOptions());
  EXPECT_NE(server.port(), 0);
  EXPECT_EQ(server.Url(Side::kLeft), "rtsp://127.0.0.1:" + std::to_string(server.port()) + "/left");
  const auto [left, right] = ReadBoth(server, 2.0);
  for (const auto& [side, log] : {std::pair{Side::kLeft, &left}, std::pair{Side::kRight, &right}}) {
    const char* name = side == Side::kLeft ? "left" : "right";
    const Latency latency = MeasureLatency(server, side, *log);
    std::printf(
        "%s: %zu frames, %d distinct codes, %d unreadable; after open: %d frames at %.2f fps, "
        "latency median %.1f ms, max %.1f ms (%d frames behind); %d frames queued during open, "
        "up to %.1f ms old (%d frames behind)\n",
        name, log->frames.size(), DistinctCodes(*log), log->unreadable, latency.count, latency.fps,
        latency.median_ms, latency.max_ms, latency.max_frames_behind, latency.startup_count,
        latency.startup_max_ms, latency.startup_max_frames_behind);
    EXPECT_TRUE(log->opened) << name;
    EXPECT_FALSE(log->failed_at.has_value()) << name;
    EXPECT_TRUE(Increasing(*log)) << name;
    EXPECT_GE(DistinctCodes(*log), 15) << name;
    EXPECT_LE(log->unreadable, 1) << name;
    EXPECT_GE(latency.count, 12) << name;
    EXPECT_GT(latency.median_ms, 0.0) << name;
    // Frames reach the client as they are pushed, none queued behind newer ones.
    EXPECT_LE(latency.max_frames_behind, 2) << name;
    EXPECT_LE(latency.startup_max_frames_behind, 10) << name;
  }
}

TEST(RtspTestServer, FullHdAndMjpegStreamsCarryTheCode) {
  struct Case {
    cv::Size size;
    std::string codec;
  };
  for (const Case& c : {Case{{1920, 1080}, "h264"}, Case{{640, 360}, "mjpeg"}}) {
    RtspTestServerOptions options;
    for (int i = 0; i < 3; ++i) {
      cv::Mat left, right;
      cv::resize(DemoFrames(20).first[i], left, c.size);
      cv::resize(DemoFrames(20).second[i], right, c.size);
      options.left_frames.push_back(left);
      options.right_frames.push_back(right);
    }
    options.codec = c.codec;
    RtspTestServer server(options);
    const std::optional<ReadLog> log =
        Reader(CapturePipeline(server.Url(Side::kRight)), 1.0).Wait(In(15.0));
    ASSERT_TRUE(log.has_value());
    ASSERT_TRUE(log->opened) << c.codec;
    const Latency latency = MeasureLatency(server, Side::kRight, *log);
    std::printf("%s %dx%d: %d distinct codes, %d unreadable, latency median %.1f ms, max %.1f ms\n",
                c.codec.c_str(), c.size.width, c.size.height, DistinctCodes(*log), log->unreadable,
                latency.median_ms, latency.max_ms);
    EXPECT_GE(DistinctCodes(*log), 7) << c.codec;
    EXPECT_LE(log->unreadable, 1) << c.codec;
    EXPECT_TRUE(Increasing(*log)) << c.codec;
  }
}

TEST(RtspTestServer, RejectsBadOptions) {
  const auto good = [] {
    RtspTestServerOptions options;
    options.left_frames = {SeaAndSky({640, 360})};
    options.right_frames = {SeaAndSky({640, 360})};
    return options;
  };
  RtspTestServerOptions options = good();
  options.codec = "vp9";
  EXPECT_THROW(RtspTestServer{options}, Error);
  options = good();
  options.right_frames.clear();
  EXPECT_THROW(RtspTestServer{options}, Error);
  options = good();
  options.right_frames.front() = cv::Mat(720, 1280, CV_8UC3);
  EXPECT_THROW(RtspTestServer{options}, Error);
  options = good();
  options.fps = 0.0;
  EXPECT_THROW(RtspTestServer{options}, Error);
}

TEST(RtspTestServer, RightCameraDelayedAsAsked) {
  RtspTestServerOptions options = DemoOptions();
  options.right_delay_s = 0.04;
  RtspTestServer server(options);
  const auto [left, right] = ReadBoth(server, 2.0);
  // Frames pushed before both clients were open came in bursts; leave them out.
  const Clock::time_point both_open = std::max(left.opened_at, right.opened_at);
  std::vector<double> offsets_ms, push_offsets_ms;
  // Asserted in the order of events, not in milliseconds: each right frame is pushed after the
  // left one of the same code and before the left's next (the delay is within one frame
  // period), and arrives after the left one.
  int frames = 0, pushed_in_order = 0, received_in_order = 0;
  for (const Received& r : right.frames) {
    const auto pl = server.PushTime(Side::kLeft, r.code),
               pr = server.PushTime(Side::kRight, r.code);
    if (!pl || !pr || *pl < both_open) continue;
    for (const Received& l : left.frames) {
      if (l.code != r.code) continue;
      ++frames;
      offsets_ms.push_back(Ms(r.time - l.time));
      push_offsets_ms.push_back(Ms(*pr - *pl));
      pushed_in_order += *pr > *pl && server.PushedAfter(Side::kLeft, r.code, *pr) == 0;
      received_in_order += r.time > l.time;
    }
  }
  std::printf(
      "right - left: receive %.1f ms median, push %.1f ms median; of %d frames, %d pushed and %d "
      "received in order\n",
      Median(offsets_ms), Median(push_offsets_ms), frames, pushed_in_order, received_in_order);
  ASSERT_GE(frames, 10);
  EXPECT_GE(pushed_in_order, frames - 1);
  EXPECT_GE(received_in_order, frames - 1);
}

TEST(RtspTestServer, StoppedCameraDropsOutAndComesBack) {
  RtspTestServer server(DemoOptions());
  Reader left(CapturePipeline(server.Url(Side::kLeft)), 4.0);
  Reader right(CapturePipeline(server.Url(Side::kRight)), 4.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  const Clock::time_point stopped_at = Clock::now();
  server.StopMount(Side::kRight);
  std::printf("StopMount took %.1f ms\n", Ms(Clock::now() - stopped_at));

  const std::optional<ReadLog> right_log = right.Wait(stopped_at + std::chrono::seconds(5));
  ASSERT_TRUE(right_log.has_value()) << "right read() still blocked 5 s after StopMount";
  ASSERT_TRUE(right_log->opened);
  ASSERT_TRUE(right_log->failed_at.has_value()) << "right still reading after StopMount";
  const ReadLog& before = *right_log;
  std::printf("right read() failed %.1f ms after StopMount began, after %zu frames\n",
              Ms(*before.failed_at - stopped_at), before.frames.size());
  EXPECT_LT(Ms(*before.failed_at - stopped_at), 3000.0);
  EXPECT_GE(DistinctCodes(before), 6);

  const Clock::time_point refused_from = Clock::now();
  const std::optional<ReadLog> refused =
      Reader(CapturePipeline(server.Url(Side::kRight)), 0.5).Wait(In(10.0));
  ASSERT_TRUE(refused.has_value()) << "open of a stopped mount hung";
  std::printf("open of the stopped mount: %s after %.1f ms\n",
              refused->opened ? "opened" : "refused", Ms(Clock::now() - refused_from));
  EXPECT_FALSE(refused->opened);

  // The left camera never noticed.
  const std::optional<ReadLog> left_log = left.Wait(In(10.0));
  ASSERT_TRUE(left_log.has_value());
  EXPECT_FALSE(left_log->failed_at.has_value());
  EXPECT_TRUE(Increasing(*left_log));
  EXPECT_GE(DistinctCodes(*left_log), 30);

  server.RestartMount(Side::kRight);
  const std::optional<ReadLog> after =
      Reader(CapturePipeline(server.Url(Side::kRight)), 1.0).Wait(In(15.0));
  ASSERT_TRUE(after.has_value());
  ASSERT_TRUE(after->opened);
  ASSERT_FALSE(after->frames.empty());
  std::printf("after RestartMount: %zu frames in 1 s, first code %u (last before the stop %u)\n",
              after->frames.size(), after->frames.front().code, before.frames.back().code);
  EXPECT_GE(DistinctCodes(*after), 7);
  EXPECT_TRUE(Increasing(*after));
  // Frame numbers kept counting with wall time while the camera was off.
  EXPECT_GT(after->frames.front().code, before.frames.back().code + 10);
}

TEST(RtspTestServer, CutOffEndsATcpClientAtOnce) {
  RtspTestServer server(DemoOptions());
  Reader right(CapturePipeline(server.Url(Side::kRight), /*tcp=*/true), 10.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const Clock::time_point stopped_at = Clock::now();
  server.StopMount(Side::kRight, RtspTestServer::StopMode::kCutOff);
  const std::optional<ReadLog> log = right.Wait(stopped_at + std::chrono::seconds(5));
  ASSERT_TRUE(log.has_value()) << "a TCP client still blocked 5 s after the cut-off";
  ASSERT_TRUE(log->failed_at.has_value());
  std::printf("cut off over TCP: read() failed %.1f ms after StopMount, after %zu frames\n",
              Ms(*log->failed_at - stopped_at), log->frames.size());
  EXPECT_GE(DistinctCodes(*log), 5);
}

int ThreadCount() {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) {
    (void)entry;
    ++n;
  }
  return n;
}

TEST(RtspTestServer, DestructorEndsConnectedClientsAndLeavesNoThreads) {
  // GStreamer keeps a few pool threads after its first use; a second round must add none.
  std::vector<int> threads_after;
  for (int round = 0; round < 2; ++round) {
    std::optional<Reader> reader;
    Clock::time_point destroyed_at;
    {
      RtspTestServer server(DemoOptions());
      reader.emplace(CapturePipeline(server.Url(Side::kLeft)), 10.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(1000));
      destroyed_at = Clock::now();
    }
    const double shutdown_ms = Ms(Clock::now() - destroyed_at);
    const std::optional<ReadLog> log = reader->Wait(destroyed_at + std::chrono::seconds(5));
    ASSERT_TRUE(log.has_value()) << "the client still blocked 5 s after the server went";
    ASSERT_TRUE(log->failed_at.has_value());
    EXPECT_GE(DistinctCodes(*log), 5);
    EXPECT_LT(shutdown_ms, 3000.0);
    reader.reset();
    threads_after.push_back(ThreadCount());
    std::printf("round %d: server shut down in %.1f ms with a client connected; %d threads left\n",
                round, shutdown_ms, threads_after.back());
  }
  EXPECT_LE(threads_after[1], threads_after[0]);
}

}  // namespace
}  // namespace lookout::testing
