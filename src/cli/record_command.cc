// lookout record LEFT RIGHT -o DIR: live stereo cameras to a recording (issue 8).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "core/live/live_recorder.h"
#include "core/live/live_stereo_source.h"
#include "core/util/check.h"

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
};

std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted = true; }

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string CameraLine(const CameraStatus& camera, double now_s) {
  std::ostringstream text;
  text << camera.name << " " << CameraStateName(camera.state);
  if (camera.state == CameraState::kStreaming) {
    text << " " << std::fixed << std::setprecision(1) << camera.fps << " fps";
  } else if (camera.state == CameraState::kLost) {
    text << " for " << std::fixed << std::setprecision(0) << now_s - camera.since_s << " s ("
         << camera.error << "), retry in " << std::setprecision(1) << camera.retry_in_s << " s";
  }
  return text.str();
}

std::string StatusLine(const LiveStatus& live, const RecorderStatus* recorder, double now_s) {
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

// The calibration written into the recording: the rig file, or a note saying where it goes.
std::string CalibrationYaml(const std::string& rig_path, const std::string& output) {
  if (rig_path.empty()) {
    return "# Recorded by `lookout record` without --rig. Calibrate the pair and write the rig\n"
           "# here (lookout calibrate ... -o " + output + "/calibration.yaml) to process it.\n";
  }
  std::ifstream file(rig_path, std::ios::binary);
  LOOKOUT_CHECK(file) << "--rig: cannot read " << rig_path;
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

// Waits until a few pairs came, for the image size and the frame rate; nullopt on Ctrl-C.
std::optional<StereoFrame> FirstPair(LiveStereoSource* source, double timeout_s, bool quiet) {
  const Clock::time_point start = Clock::now();
  Clock::time_point last_line = start;
  int pairs = 0;
  StereoFrame frame;
  while (!g_interrupted) {
    LOOKOUT_CHECK(SecondsSince(start) < timeout_s)
        << "no stereo pair within " << timeout_s << " s: "
        << StatusLine(source->status(), nullptr, SecondsSince(start));
    if (source->NextFor(&frame, std::chrono::milliseconds(100)) && !frame.left.empty() &&
        !frame.right.empty() && ++pairs >= 5) {
      return frame;
    }
    if (!quiet && SecondsSince(last_line) > 1.0) {
      last_line = Clock::now();
      std::cerr << "connecting: " << StatusLine(source->status(), nullptr, SecondsSince(start)) << "\n";
    }
  }
  return std::nullopt;
}

void RunRecord(RecordArgs args, const GlobalOptions& global) {
  args.live.pair_tolerance_s = args.tolerance_ms / 1e3;
  args.live.right_delay_s = args.right_delay_ms / 1e3;
  CheckNamingFlags([&] { args.live.Check(); });
  CheckNamingFlags([&] { args.recorder.Check(); });
  LOOKOUT_CHECK(args.duration_s >= 0.0 && std::isfinite(args.duration_s))
      << "--duration-s must be >= 0, got " << args.duration_s;
  const std::string calibration = CalibrationYaml(args.rig, args.output);

  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  LiveStereoSource source(args.live);
  const std::optional<StereoFrame> first = FirstPair(&source, args.connect_timeout_s, global.json);
  if (!first) throw Error("interrupted before the cameras delivered a pair; nothing recorded");

  RecordingInfo info;
  info.source = "live:" + args.live.left + " | " + args.live.right;
  const PairingStats pairing = source.status().pairing;
  const double period_s = std::max(pairing.period_s[0], pairing.period_s[1]);
  info.fps = args.fps > 0.0 ? args.fps : period_s > 0.0 ? std::round(100.0 / period_s) / 100.0 : 10.0;
  info.video_codec = args.codec;
  info.h264_crf = args.crf;
  info.width_px = first->left.cols;
  info.height_px = first->left.rows;
  LOOKOUT_CHECK(first->right.size() == first->left.size())
      << "the cameras deliver different sizes: left " << first->left.cols << "x"
      << first->left.rows << ", right " << first->right.cols << "x" << first->right.rows
      << " (a recording holds one size)";

  LiveRecorder recorder(args.output, info, calibration, args.recorder);
  const Clock::time_point start = Clock::now();
  Clock::time_point last_line = start;
  int64_t size_mismatches = 0;
  while (!g_interrupted && (args.duration_s <= 0.0 || SecondsSince(start) < args.duration_s)) {
    StereoFrame frame;
    if (source.NextFor(&frame, std::chrono::milliseconds(100))) {
      if (!frame.left.empty() && !frame.right.empty() &&
          (frame.left.cols != info.width_px || frame.left.rows != info.height_px ||
           frame.right.size() != frame.left.size())) {
        ++size_mismatches;  // a camera that changed its resolution: not this recording's size
      } else {
        recorder.Submit(frame);
      }
    }
    const RecorderStatus status = recorder.status();
    if (!status.recording) break;  // stopped by itself: the disk, a write error
    if (!global.json && SecondsSince(last_line) >= 1.0) {
      last_line = Clock::now();
      std::cerr << StatusLine(source.status(), &status, SecondsSince(start)) << "\n";
    }
  }
  recorder.Stop();
  const LiveStatus live = source.status();
  source.Stop();
  const RecorderStatus status = recorder.status();
  const double wall_s = SecondsSince(start);

  std::ostringstream text;
  text << std::fixed << std::setprecision(1);
  text << "recorded " << status.frames_written << " stereo pairs (" << info.width_px << "x"
       << info.height_px << ", " << info.fps << " fps nominal, " << info.video_codec << ", "
       << status.elapsed_s << " s) to "
       << args.output << "\n"
       << "  dropped by the recorder: " << status.frames_dropped
       << ", left out while a camera was lost: " << status.single_frames
       << ", unpaired images: left " << live.pairing.unpaired[0] << ", right "
       << live.pairing.unpaired[1] << "\n"
       << "  right - left offset: " << live.pairing.offset_s * 1e3 << " ms (spread "
       << live.pairing.offset_spread_s * 1e3 << " ms), pairing tolerance "
       << live.pairing.tolerance_s * 1e3 << " ms\n"
       << "  reconnections: left " << live.cameras[0].reconnects << ", right "
       << live.cameras[1].reconnects << "\n";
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
        {"fps", info.fps},
        {"width_px", info.width_px},
        {"height_px", info.height_px},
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
