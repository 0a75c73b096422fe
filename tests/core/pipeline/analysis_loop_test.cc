#include "core/pipeline/analysis_loop.h"

#include "core/pipeline/pipeline.h"
#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

// Logs what it was asked to do, in order.
class LoggingAnalyzer : public FrameAnalyzer {
 public:
  explicit LoggingAnalyzer(std::vector<std::string>* log) : log_(log) {}
  FrameResult Analyze(const StereoFrame& frame) override {
    if (frame.index == 3) throw Error("frame 3 is bad");
    log_->push_back("process " + std::to_string(frame.index));
    FrameResult result;
    result.frame_index = frame.index;
    return result;
  }
  void Reset() override { log_->push_back("reset"); }
  int AcquireManualTarget(const Eigen::Vector2d& px) override {
    log_->push_back("acquire " + std::to_string(static_cast<int>(px.x())));
    return 7;
  }

 private:
  std::vector<std::string>* log_;  // written on the loop's thread only
};

PlaybackFrame Frame(int64_t index, bool restart = false) {
  PlaybackFrame f;
  f.frame.index = index;
  f.restart = restart;
  return f;
}

TEST(AnalysisLoop, ProcessesFramesAndRunsCommandsBetweenThem) {
  std::vector<std::string> log;
  LatestSlot<PlaybackFrame> slot;
  AnalysisLoop loop(std::make_unique<LoggingAnalyzer>(&log), &slot);
  std::mutex mutex;
  std::vector<int64_t> results;
  std::vector<std::string> errors;
  std::atomic<bool> stop{false};
  std::thread thread([&] {
    loop.Run([&] { return stop.load(); },
             [&](PlaybackFrame&&, FrameResult&& r) {
               std::lock_guard<std::mutex> lock(mutex);
               results.push_back(r.frame_index);
             },
             [&](const std::string& message) {
               std::lock_guard<std::mutex> lock(mutex);
               errors.push_back(message);
             });
  });
  const auto wait_results = [&](size_t n) {
    for (int i = 0; i < 2000; ++i) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (results.size() + errors.size() >= n) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  };
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(0, true)));
  ASSERT_TRUE(wait_results(1));
  int acquired = 0;
  loop.Post([&](FrameAnalyzer& p) { acquired = p.AcquireManualTarget({42.0, 1.0}); });
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(1)));
  ASSERT_TRUE(wait_results(2));
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(3)));  // fails, reported, the loop goes on
  ASSERT_TRUE(wait_results(3));
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(4, true)));
  ASSERT_TRUE(wait_results(4));
  stop = true;
  slot.Close();
  thread.join();
  EXPECT_EQ(results, (std::vector<int64_t>{0, 1, 4}));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("frame 3"), std::string::npos);
  EXPECT_EQ(acquired, 7);
  EXPECT_EQ(log, (std::vector<std::string>{"reset", "process 0", "acquire 42", "process 1", "reset",
                                           "process 4"}));
}

TEST(AnalysisLoop, ACommandPostedWhileIdleRunsWithoutAFrame) {
  std::vector<std::string> log;
  LatestSlot<PlaybackFrame> slot;
  AnalysisLoop loop(std::make_unique<LoggingAnalyzer>(&log), &slot);
  std::atomic<int> acquired{0};
  std::thread thread([&] {
    loop.Run([] { return false; }, [](PlaybackFrame&&, FrameResult&&) {},
             [](const std::string&) {});
  });
  loop.Post([&](FrameAnalyzer& p) { acquired = p.AcquireManualTarget({1.0, 1.0}); });
  for (int i = 0; i < 2000 && acquired == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  slot.Close();  // ends Run(): the input is closed
  thread.join();
  EXPECT_EQ(acquired, 7);
}

// Reports the tracker's confirm_hits of the options each frame ran with.
class OptionsAnalyzer : public FrameAnalyzer {
 public:
  FrameResult Analyze(const StereoFrame& frame) override {
    const std::shared_ptr<const PipelineOptions> options = this->options();
    FrameResult result;
    result.frame_index = options ? options->tracking.confirm_hits : -1;
    (void)frame;
    return result;
  }
};

std::shared_ptr<const PipelineOptions> WithConfirmHits(int hits) {
  auto options = std::make_shared<PipelineOptions>();
  options->tracking.confirm_hits = hits;
  return options;
}

TEST(FrameAnalyzer, OptionsSetFromAnotherThreadReachTheNextFrame) {
  LatestSlot<PlaybackFrame> slot;
  auto owned = std::make_unique<OptionsAnalyzer>();
  FrameAnalyzer* analyzer = owned.get();
  EXPECT_EQ(analyzer->options(), nullptr);
  analyzer->SetOptions(WithConfirmHits(2));
  AnalysisLoop loop(std::move(owned), &slot);
  std::mutex mutex;
  std::vector<int64_t> seen;
  std::thread thread([&] {
    loop.Run([] { return false; },
             [&](PlaybackFrame&&, FrameResult&& r) {
               std::lock_guard<std::mutex> lock(mutex);
               seen.push_back(r.frame_index);
             },
             [](const std::string&) {});
  });
  const auto wait_seen = [&](size_t n) {
    for (int i = 0; i < 2000; ++i) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (seen.size() >= n) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  };
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(0)));
  ASSERT_TRUE(wait_seen(1));
  // Swapped from this thread while the worker runs: the next frame sees the new options.
  analyzer->SetOptions(WithConfirmHits(9));
  analyzer->SetOptions(nullptr);  // ignored
  ASSERT_TRUE(slot.PutWhenEmpty(Frame(1)));
  ASSERT_TRUE(wait_seen(2));
  // Many swaps racing the frames: each frame sees one whole set, never a torn one.
  std::thread setter([&] {
    for (int i = 0; i < 200; ++i) analyzer->SetOptions(WithConfirmHits(10 + i % 5));
  });
  for (int64_t i = 2; i < 12; ++i) ASSERT_TRUE(slot.PutWhenEmpty(Frame(i)));
  setter.join();
  ASSERT_TRUE(wait_seen(3));
  slot.Close();
  thread.join();
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[0], 2);
  EXPECT_EQ(seen[1], 9);
  for (size_t i = 2; i < seen.size(); ++i) {
    EXPECT_TRUE(seen[i] == 9 || (seen[i] >= 10 && seen[i] <= 14)) << seen[i];
  }
}

}  // namespace
}  // namespace lookout
