// lookout record LEFT RIGHT -o DIR: live stereo cameras to a recording (issue 8).
#include "cli/command.h"
#include "cli/live_common.h"
#include "core/geometry/rig_io.h"
#include "core/live/live_recorder.h"
#include "core/live/live_stereo_source.h"
#include "core/pipeline/bridge_link.h"
#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace lookout::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct RecordArgs {
  LiveOptions live;
  std::string output;
  std::string rig;
  double duration_s = 0.0;  // 0: until Ctrl-C
  double fps = 0.0;         // 0: measured from the first pairs
  double tolerance_ms = 0.0;
  double right_delay_ms = 0.0;
  double connect_timeout_s = 15.0;
  std::string codec = "h264";
  int crf = 14;
  RecorderOptions recorder;
  std::vector<std::string> nav;  // navigation inputs, into nav.nmea
};

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void RunRecord(RecordArgs args, const GlobalOptions& global) {
  args.live.pair_tolerance_s = args.tolerance_ms / 1e3;
  args.live.right_delay_s = args.right_delay_ms / 1e3;
  CheckNamingFlags([&] { args.live.Check(); });
  CheckNamingFlags([&] { args.recorder.Check(); });
  LOOKOUT_CHECK(args.duration_s >= 0.0 && std::isfinite(args.duration_s))
      << "--duration-s must be >= 0, got " << args.duration_s;
  if (!args.rig.empty()) LoadRig(args.rig);  // a bad rig file is named before connecting

  BridgeInputs nav(args.nav, nullptr);  // started now: a serial port or port in use is named early
  CatchInterrupts();
  LiveStereoSource source(args.live);
  const std::optional<StereoFrame> first =
      WaitForPairs(&source, args.connect_timeout_s, global.json);
  if (!first) throw Error("interrupted before the cameras delivered a pair; nothing recorded");

  const cv::Size size = first->left.size();
  const double fps = PairRate(source, args.fps);
  LOOKOUT_CHECK(first->right.size() == size)
      << "the cameras deliver different sizes: left " << size.width << "x" << size.height
      << ", right " << first->right.cols << "x" << first->right.rows
      << " (a recording holds one size)";
  LiveRecordingSpec spec{args.output, args.rig, args.codec, args.crf, args.recorder};
  const std::unique_ptr<LiveRecorder> recorder =
      StartLiveRecording(spec, args.live.left, args.live.right, size, fps);
  nav.SetRecorder([r = recorder.get()](double t, const std::string& s) { r->SubmitNav(t, s); });
  const Clock::time_point start = Clock::now();
  Clock::time_point last_line = start;
  int64_t size_mismatches = 0;
  while (!Interrupted() && (args.duration_s <= 0.0 || SecondsSince(start) < args.duration_s)) {
    StereoFrame frame;
    if (source.NextFor(&frame, std::chrono::milliseconds(100))) {
      if (!frame.left.empty() && !frame.right.empty() &&
          (frame.left.size() != size || frame.right.size() != size)) {
        ++size_mismatches;  // a camera that changed its resolution: not this recording's size
      } else {
        recorder->Submit(frame);
      }
    }
    const RecorderStatus status = recorder->status();
    if (!status.recording) break;  // stopped by itself: the disk, a write error
    if (!global.json && SecondsSince(last_line) >= 1.0) {
      last_line = Clock::now();
      std::cerr << LiveStatusLine(source, &status) << "\n";
      if (!args.nav.empty()) std::cerr << "  " << nav.StatusLine() << "\n";
    }
  }
  nav.SetRecorder(nullptr);
  recorder->Stop();
  const LiveStatus live = source.status();
  source.Stop();
  const RecorderStatus status = recorder->status();
  const double wall_s = SecondsSince(start);

  std::ostringstream text;
  text << std::fixed << std::setprecision(1);
  text << "recorded " << status.frames_written << " stereo pairs (" << size.width << "x"
       << size.height << ", " << fps << " fps nominal, " << args.codec << ", " << status.elapsed_s
       << " s) to " << args.output << "\n"
       << "  dropped by the recorder: " << status.frames_dropped
       << ", left out while a camera was lost: " << status.single_frames
       << ", unpaired images: left " << live.pairing.unpaired[0] << ", right "
       << live.pairing.unpaired[1] << "\n"
       << "  right - left offset: " << live.pairing.offset_s * 1e3 << " ms (spread "
       << live.pairing.offset_spread_s * 1e3 << " ms), pairing tolerance "
       << live.pairing.tolerance_s * 1e3 << " ms\n"
       << "  reconnections: left " << live.cameras[0].reconnects << ", right "
       << live.cameras[1].reconnects << "\n";
  if (!args.nav.empty()) {
    text << "  " << nav.StatusLine() << "; into nav.nmea";
    if (status.nav_dropped > 0) text << " (" << status.nav_dropped << " lines dropped: backlog)";
    text << "\n";
  }
  if (size_mismatches > 0) {
    text << "  left out: " << size_mismatches << " pairs of another image size\n";
  }
  if (!status.stopped_because.empty()) text << "  " << status.stopped_because << "\n";
  Emit(global,
       {{"recording", args.output},
        {"frames_written", status.frames_written},
        {"frames_dropped", status.frames_dropped},
        {"single_frames", status.single_frames},
        {"unpaired_left", live.pairing.unpaired[0]},
        {"unpaired_right", live.pairing.unpaired[1]},
        {"offset_ms", live.pairing.offset_s * 1e3},
        {"offset_spread_ms", live.pairing.offset_spread_s * 1e3},
        {"fps", fps},
        {"width_px", size.width},
        {"height_px", size.height},
        {"elapsed_s", status.elapsed_s},
        {"wall_s", wall_s},
        {"reconnects_left", live.cameras[0].reconnects},
        {"reconnects_right", live.cameras[1].reconnects},
        {"stopped_because", status.stopped_because}},
       text.str());
  if (!status.stopped_because.empty()) throw Error(status.stopped_because);
}

}  // namespace

void AddRecordCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record",
      "Record live stereo cameras (rtsp://..., v4l2:///dev/videoN, gst:PIPELINE, file:PATH) "
      "into a recording directory; Ctrl-C stops and closes it");
  cmd->add_option("left", args->live.left, "Left (port) camera source")->required();
  cmd->add_option("right", args->live.right, "Right (starboard) camera source")->required();
  cmd->add_option("-o,--output", args->output, "Recording directory to create")->required();
  cmd->add_option("--rig", args->rig, "Rig calibration to store with the recording");
  cmd->add_option("--duration-s", args->duration_s, "Stop after this many seconds (0: Ctrl-C)");
  cmd->add_option("--nav", args->nav,
                  "Navigation input recorded into nav.nmea with receive times, repeatable: "
                  "udp://:10110, tcp://HOST:PORT, serial:///dev/ttyUSB0?baud=38400, "
                  "gpsd://localhost:2947");
  cmd->add_option("--fps", args->fps, "Nominal frame rate for recording.yaml (default: measured)");
  cmd->add_option("--codec", args->codec,
                  "Video coding: h264 (intra-only, near-lossless, small; default), utvideo "
                  "(lossless, fast, large) or ffv1 (lossless, slow)")
      ->check(CLI::IsMember({"h264", "utvideo", "ffv1"}));
  cmd->add_option("--crf", args->crf, "H.264 quality, 0 (lossless) to 51 (default 14)")
      ->check(CLI::Range(0, 51));
  cmd->add_option("--tolerance-ms", args->tolerance_ms,
                  "Pair images at most this far apart (default: half a frame period)");
  cmd->add_option("--right-delay-ms", args->right_delay_ms,
                  "Known extra delay of the right stream, removed before pairing");
  cmd->add_option("--rtsp-latency-ms", args->live.grabber.rtsp_latency_ms,
                  "RTSP jitter buffer (default 100)");
  cmd->add_flag("!--rtsp-udp", args->live.grabber.rtsp_over_tcp,
                "RTP over UDP instead of the RTSP connection");
  cmd->add_option("--stall-timeout-s", args->live.grabber.stall_timeout_s,
                  "A stream silent this long is reopened (default 3)");
  cmd->add_option("--connect-timeout-s", args->connect_timeout_s,
                  "Give up when no pair came within this time (default 15)");
  cmd->add_option("--min-free-mb", args->recorder.min_free_mb,
                  "Stop recording below this much free disk space (default 200)");
  cmd->add_option("--max-backlog-s", args->recorder.max_backlog_s,
                  "Frames waiting for the disk beyond this are dropped (default 1)");
  cmd->callback([args, &global] { RunRecord(*args, global); });
}

}  // namespace lookout::cli
