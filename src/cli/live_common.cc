#include "cli/live_common.h"

#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace lookout::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted = true; }

std::string CameraLine(const CameraStatus& camera, double now_s) {
  std::ostringstream text;
  text << camera.name << " " << CameraStateName(camera.state);
  if (camera.state == CameraState::kStreaming) {
    text << " " << std::fixed << std::setprecision(1) << camera.fps << " fps";
  } else if (camera.state == CameraState::kLost) {
    text << " for " << std::fixed << std::setprecision(0) << std::max(0.0, now_s - camera.since_s)
         << " s (" << camera.error << "), retry in " << std::setprecision(1) << camera.retry_in_s
         << " s";
  }
  return text.str();
}

}  // namespace

void CatchInterrupts() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

bool Interrupted() { return g_interrupted; }

std::string LiveStatusLine(const LiveStereoSource& source, const RecorderStatus* recorder) {
  const LiveStatus live = source.status();
  const double now_s = source.NowS();
  std::ostringstream text;
  text << CameraLine(live.cameras[0], now_s) << " | " << CameraLine(live.cameras[1], now_s)
       << " | offset " << std::fixed << std::setprecision(1) << live.pairing.offset_s * 1e3
       << " ms";
  if (recorder) {
    text << " | recorded " << recorder->frames_written << " pairs (" << std::setprecision(1)
         << recorder->elapsed_s << " s), dropped " << recorder->frames_dropped << ", "
         << (recorder->free_bytes >> 20) << " MB free";
  }
  return text.str();
}

std::optional<StereoFrame> WaitForPairs(LiveStereoSource* source, double timeout_s, bool quiet) {
  const Clock::time_point start = Clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  double last_line_s = 0.0;
  int pairs = 0;
  StereoFrame frame;
  while (!Interrupted()) {
    // The camera clocks count from the source's start, which is a moment before ours.
    LOOKOUT_CHECK(seconds() < timeout_s)
        << "no stereo pair within " << timeout_s << " s: " << LiveStatusLine(*source, nullptr);
    // A second of pairs: enough to measure the frame rate (and the cameras have settled).
    if (source->NextFor(&frame, std::chrono::milliseconds(100)) && !frame.left.empty() &&
        !frame.right.empty() && ++pairs >= 10 && seconds() > 1.0) {
      return frame;
    }
    if (!quiet && seconds() - last_line_s > 1.0) {
      last_line_s = seconds();
      std::cerr << "connecting: " << LiveStatusLine(*source, nullptr) << "\n";
    }
  }
  return std::nullopt;
}

double PairRate(const LiveStereoSource& source, double fps) {
  if (fps > 0.0) return fps;
  const PairingStats pairing = source.status().pairing;
  const double period_s = std::max(pairing.period_s[0], pairing.period_s[1]);
  return period_s > 0.0 ? std::round(100.0 / period_s) / 100.0 : 10.0;
}

}  // namespace lookout::cli
