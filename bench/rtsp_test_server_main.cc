// The loopback RTSP test server (tests/live) in a process of its own, for live_bench: the
// bench's own CPU use is then the receiving side's only (decode, pairing, recording).
//   rtsp_test_server_main --width W --height H [--fps F] [--right-delay-s D] [--codec h264|mjpeg]
// Prints "port N" once the server runs, then "push SIDE CODE NS" for every frame pushed (SIDE 0
// left, 1 right; NS on steady_clock, which is CLOCK_MONOTONIC and so shared with the parent).
// Runs until SIGTERM or SIGINT.
#include "core/sim/frame_renderer.h"
#include "core/sim/scenario.h"
#include "core/util/resources.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "live/frame_code.h"
#include "live/rtsp_test_server.h"

namespace {

using Clock = std::chrono::steady_clock;
using lookout::testing::RtspTestServer;
using lookout::testing::RtspTestServerOptions;
using lookout::testing::Side;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void OnStop(int) { g_stop = 1; }

// Four stereo pairs of the demo scenario at the asked size: a real scene for the encoder.
void RenderFrames(int width, int height, RtspTestServerOptions* options) {
  lookout::Scenario scenario = lookout::LoadScenario(lookout::ResourcePath("scenarios/demo.yaml"));
  scenario.rig.camera.width_px = width;
  scenario.rig.camera.height_px = height;
  scenario.supersampling = 1;
  const lookout::StereoSimulator simulator(scenario);
  for (int i = 0; i < 4; ++i) {
    const lookout::SimulatedFrame f = simulator.Render(i * 25);
    options->left_frames.push_back(f.frame.left);
    options->right_frames.push_back(f.frame.right);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int width = 1920, height = 1080;
  RtspTestServerOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--width")
      width = std::atoi(value);
    else if (flag == "--height")
      height = std::atoi(value);
    else if (flag == "--fps")
      options.fps = std::atof(value);
    else if (flag == "--right-delay-s")
      options.right_delay_s = std::atof(value);
    else if (flag == "--codec")
      options.codec = value;
    else {
      std::fprintf(stderr, "rtsp_test_server_main: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  std::signal(SIGTERM, OnStop);
  std::signal(SIGINT, OnStop);
  try {
    RenderFrames(width, height, &options);
    // Taken before the server's own start: due times estimated from it are early, never late.
    const Clock::time_point start = Clock::now();
    RtspTestServer server(options);
    std::printf("port %d\n", server.port());
    std::fflush(stdout);

    // Frame k of a side is due at start + k/fps (+ the right delay). PushTime knows it once
    // pushed; a frame still unknown long after it was due went out to no client.
    int64_t next[2] = {0, 0};
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const double now_s = std::chrono::duration<double>(Clock::now() - start).count();
      for (int s = 0; s < 2; ++s) {
        const Side side = s == 0 ? Side::kLeft : Side::kRight;
        while (true) {
          const double due_s = next[s] / options.fps + (s == 1 ? options.right_delay_s : 0.0);
          if (due_s > now_s) break;
          const uint32_t code = static_cast<uint32_t>(next[s]) & lookout::testing::kFrameCodeMask;
          if (const auto pushed = server.PushTime(side, code)) {
            std::printf("push %d %u %lld\n", s, code,
                        static_cast<long long>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                   pushed->time_since_epoch())
                                                   .count()));
          } else if (now_s - due_s < 5.0) {
            break;  // maybe not pushed yet
          }
          ++next[s];
        }
      }
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtsp_test_server_main: %s\n", e.what());
    return 1;
  }
  return 0;
}
