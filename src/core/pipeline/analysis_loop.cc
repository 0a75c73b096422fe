#include "core/pipeline/analysis_loop.h"

#include <chrono>
#include <exception>
#include <utility>

namespace lookout {
namespace {

// A safety net only: Post() and Close() wake the loop at once.
constexpr std::chrono::milliseconds kStopCheckInterval(200);

}  // namespace

AnalysisLoop::AnalysisLoop(std::unique_ptr<FrameAnalyzer> analyzer,
                           LatestSlot<PlaybackFrame>* input)
    : analyzer_(std::move(analyzer)), input_(input) {}

AnalysisLoop::~AnalysisLoop() = default;

void AnalysisLoop::Post(Command command) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(std::move(command));
  }
  input_->Interrupt();
}

void AnalysisLoop::Run(const std::function<bool()>& stop_requested, const ResultSink& on_result,
                       const ErrorSink& on_error) {
  while (!stop_requested()) {
    RunCommands(on_error);
    std::optional<PlaybackFrame> frame = input_->TakeFor(kStopCheckInterval);
    if (!frame) {
      if (input_->closed()) return;
      continue;
    }
    RunCommands(on_error);
    try {
      if (frame->restart) analyzer_->Reset();
      FrameResult result = analyzer_->Analyze(frame->frame);
      on_result(std::move(*frame), std::move(result));
    } catch (const std::exception& e) {
      on_error(e.what());
    }
  }
}

void AnalysisLoop::RunCommands(const ErrorSink& on_error) {
  std::vector<Command> commands;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands.swap(commands_);
  }
  for (Command& command : commands) {
    try {
      command(*analyzer_);
    } catch (const std::exception& e) {
      on_error(e.what());
    }
  }
}

}  // namespace lookout
