// A pair of loopback RTSP cameras playing a recording's first frames in a loop, for the RTSP
// soak (scripts/soak.sh --rtsp) and for trying `lookout watch` against network cameras by hand:
//   lookout_rtsp_camera_pair RECORDING [FRAMES] [SECONDS]
// Prints the left and right URLs, one per line, then serves at the recording's rate until
// SECONDS pass (default: until SIGINT or SIGTERM). FRAMES (default 300) bounds the memory.

#include "core/io/recording.h"
#include "core/io/stereo_frame.h"
#include "core/util/check.h"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <string>

#include "live/rtsp_test_server.h"

namespace {

lookout::testing::RtspTestServerOptions FramesOf(const std::string& dir, int frames) {
  lookout::RecordingReader reader(dir);
  lookout::testing::RtspTestServerOptions options;
  options.fps = reader.info().fps;
  lookout::StereoFrame frame;
  while (static_cast<int>(options.left_frames.size()) < frames && reader.ReadNext(&frame)) {
    options.left_frames.push_back(frame.left);
    options.right_frames.push_back(frame.right);
  }
  LOOKOUT_CHECK(!options.left_frames.empty()) << dir << ": the recording has no frames";
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s RECORDING [FRAMES] [SECONDS]\n", argv[0]);
    return 2;
  }
  try {
    const int frames = argc > 2 ? std::stoi(argv[2]) : 300;
    const long seconds = argc > 3 ? std::stol(argv[3]) : 0;
    // Blocked before the server's threads start, so that only sigtimedwait below takes them.
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
    lookout::testing::RtspTestServer server(FramesOf(argv[1], frames));
    std::printf("%s\n%s\n", server.Url(lookout::testing::Side::kLeft).c_str(),
                server.Url(lookout::testing::Side::kRight).c_str());
    std::fflush(stdout);
    if (seconds > 0) {
      const timespec timeout{seconds, 0};
      sigtimedwait(&stop, nullptr, &timeout);
    } else {
      int signal = 0;
      sigwait(&stop, &signal);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lookout_rtsp_camera_pair: %s\n", e.what());
    return 1;
  }
}
