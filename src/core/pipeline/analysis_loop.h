#pragma once

#include "core/io/paced_playback.h"
#include "core/pipeline/frame_analyzer.h"
#include "core/util/latest_slot.h"

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lookout {

// The processing thread's loop (GUIDE §3), free of Qt: takes frames from a slot, applies the
// commands posted since the last frame, processes, and hands each result on. The stop check is
// injected so tests call Run() on their own thread.
class AnalysisLoop {
 public:
  using Command = std::function<void(FrameAnalyzer&)>;
  // Called on the processing thread with the frame and what it produced.
  using ResultSink = std::function<void(PlaybackFrame&& frame, FrameResult&& result)>;
  using ErrorSink = std::function<void(const std::string& message)>;

  AnalysisLoop(std::unique_ptr<FrameAnalyzer> analyzer, LatestSlot<PlaybackFrame>* input);
  ~AnalysisLoop();

  // Thread-safe: runs `command` on the processing thread before the next frame (at once when
  // idle). Commands run in the order posted.
  void Post(Command command);

  // Until `stop_requested()` is true or the input is closed. A frame or command that fails
  // is reported to `on_error` and skipped; the loop goes on.
  void Run(const std::function<bool()>& stop_requested, const ResultSink& on_result,
           const ErrorSink& on_error);

 private:
  void RunCommands(const ErrorSink& on_error);

  std::unique_ptr<FrameAnalyzer> analyzer_;
  LatestSlot<PlaybackFrame>* input_;
  std::mutex mutex_;
  std::vector<Command> commands_;
};

}  // namespace lookout
