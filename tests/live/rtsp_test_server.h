#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace lookout::testing {

// Which camera of the stereo pair a mount serves.
enum class Side { kLeft, kRight };

struct RtspTestServerOptions {
  // BGR 8-bit images, all of one size (at least 528 x 48 px for the frame code), played in a
  // loop; each side needs at least one.
  std::vector<cv::Mat> left_frames;
  std::vector<cv::Mat> right_frames;
  double fps = 10.0;
  // The right camera's frames are pushed this much later than the left's: a deliberate
  // capture-time offset between the cameras, seconds (>= 0).
  double right_delay_s = 0.0;
  // "h264" (x264enc, zero latency, a key frame each second) or "mjpeg" (jpegenc).
  std::string codec = "h264";
};

// A loopback RTSP server that plays two test streams, rtsp://127.0.0.1:PORT/left and /right,
// as a pair of live network cameras would, for tests of live stereo sources. Frame k goes out at
// start + k/fps (left) and start + k/fps + right_delay_s (right) of the steady clock, stamped
// with StampFrameCode(k) (24 bits: codes wrap after 2^24 frames), so that a client can measure
// latency and the offset between the sides (PushTime). k counts with wall time whether or not a
// client is connected, so both sides stay in lock-step; frames are only encoded while a client's
// media exists for the mount. Clients of a mount share one media. All methods are thread-safe.
// Throws lookout::Error when the options are bad or the server cannot start.
class RtspTestServer {
 public:
  explicit RtspTestServer(RtspTestServerOptions options);
  ~RtspTestServer();
  RtspTestServer(const RtspTestServer&) = delete;
  RtspTestServer& operator=(const RtspTestServer&) = delete;

  int port() const;
  // "rtsp://127.0.0.1:PORT/left" or ".../right".
  std::string Url(Side side) const;

  // When the frame carrying `code` was handed to this side's encoder; nullopt when it was not
  // (no client then, mount stopped, or too long ago: the last 10000 codes are kept).
  std::optional<std::chrono::steady_clock::time_point> PushTime(Side side, uint32_t code) const;
  // How many frames this side pushed after the one carrying `code`, up to `by`: how far behind
  // the stream is a client that receives `code` at `by`. A count of frames, not a time, is what
  // tells a client that queues frames from one that keeps the newest (issue 25: tests assert
  // counts, not milliseconds).
  int PushedAfter(Side side, uint32_t code, std::chrono::steady_clock::time_point by) const;

  // How a stopped camera's stream ends for the clients that are connected.
  enum class StopMode {
    // The stream ends (EOS, so the server sends an RTCP BYE), then the connections close:
    // an rtspsrc client goes EOS within a fraction of a second.
    kEndOfStream,
    // The connections just close, as when the camera loses power mid-stream: an rtspsrc client
    // over TCP goes EOS at once, one over UDP only when its RTP source times out (~25 s).
    kCutOff,
  };
  // The camera stops: new connections are refused (404) until RestartMount, the mount's
  // clients are disconnected and its media is torn down. Returns when done (after ~0.3 s with
  // kEndOfStream); no-op if already stopped.
  void StopMount(Side side, StopMode mode = StopMode::kEndOfStream);
  // The camera is back: the mount is served again with fresh media. No-op if running.
  void RestartMount(Side side);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookout::testing
