#include "core/pipeline/processing_loop.h"

#include <chrono>
#include <exception>
#include <utility>

namespace lookout {
namespace {

// A safety net only: Post() and Close() wake the loop at once.
constexpr std::chrono::milliseconds kStopCheckInterval(200);

}  // namespace

ProcessingLoop::ProcessingLoop(std::unique_ptr<FrameProcessor> processor,
                               LatestSlot<PlaybackFrame>* input)
    : processor_(std::move(processor)), input_(input) {}

ProcessingLoop::~ProcessingLoop() = default;

void ProcessingLoop::Post(Command command) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(std::move(command));
  }
  input_->Interrupt();
}

void ProcessingLoop::Run(const std::function<bool()>& stop_requested, const ResultSink& on_result,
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
      if (frame->restart) processor_->Reset();
      FrameResult result = processor_->Process(frame->frame);
      on_result(std::move(*frame), std::move(result));
    } catch (const std::exception& e) {
      on_error(e.what());
    }
  }
}

void ProcessingLoop::RunCommands(const ErrorSink& on_error) {
  std::vector<Command> commands;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands.swap(commands_);
  }
  for (Command& command : commands) {
    try {
      command(*processor_);
    } catch (const std::exception& e) {
      on_error(e.what());
    }
  }
}

}  // namespace lookout
