#include "core/io/paced_playback.h"

#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace lookout {
namespace {

using Clock = std::chrono::steady_clock;

// `count` tiny frames at 10 fps; frame `bad` (when >= 0) does not decode.
class FakeSource : public FrameSource {
 public:
  explicit FakeSource(int64_t count, int64_t bad = -1) : count_(count), bad_(bad) {}
  bool Next(StereoFrame* frame) override {
    if (next_ >= count_) return false;
    if (next_ == bad_) {
      ++next_;
      throw Error("frame " + std::to_string(bad_) + " does not decode");
    }
    frame->index = next_;
    frame->left_time_s = frame->right_time_s = 0.1 * static_cast<double>(next_);
    frame->left = frame->right = cv::Mat(2, 2, CV_8UC3, cv::Scalar::all(0));
    ++next_;
    return true;
  }
  int64_t FrameCount() const override { return count_; }
  bool Seek(int64_t index) override {
    next_ = index;
    return true;
  }
  std::string Describe() const override { return "fake"; }

 private:
  int64_t count_, bad_;
  int64_t next_ = 0;
};

// Runs a PacedPlayback on a thread and records what it delivers and reports.
class PlaybackHarness {
 public:
  explicit PlaybackHarness(int64_t count, int64_t bad = -1) {
    PlaybackEvents events;
    events.playing_changed = [this](bool playing) { Record([&] { playing_.push_back(playing); }); };
    events.end_reached = [this] { Record([&] { ++ends_; }); };
    events.error = [this](const std::string& message) {
      Record([&] { errors_.push_back(message); });
    };
    playback_ = std::make_unique<PacedPlayback>(std::make_unique<FakeSource>(count, bad), events);
    playback_->SetPaced(false);
    thread_ = std::thread([this] {
      playback_->Run([this](PlaybackFrame&& frame) {
        Record([&] {
          indices_.push_back(frame.frame.index);
          restarts_.push_back(frame.restart);
        });
        return true;
      });
    });
  }
  ~PlaybackHarness() {
    playback_->Stop();
    thread_.join();
  }

  PacedPlayback& playback() { return *playback_; }
  // Waits until `done()` holds (under the lock); false after a generous timeout.
  template <typename F>
  bool WaitFor(F done) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(20), [&] { return done(); });
  }
  std::vector<int64_t> indices() {
    std::lock_guard<std::mutex> l(mutex_);
    return indices_;
  }
  std::vector<bool> restarts() {
    std::lock_guard<std::mutex> l(mutex_);
    return restarts_;
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<int64_t> indices_;
  std::vector<bool> restarts_;
  std::vector<bool> playing_;
  std::vector<std::string> errors_;
  int ends_ = 0;

 private:
  template <typename F>
  void Record(F f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      f();
    }
    changed_.notify_all();
  }

  std::unique_ptr<PacedPlayback> playback_;
  std::thread thread_;
};

TEST(PacedPlayback, ShowsTheFirstFrameThenPlaysToTheEnd) {
  PlaybackHarness h(12);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  EXPECT_TRUE(h.restarts_[0]);  // the first frame starts the tracker afresh
  h.playback().Play();
  ASSERT_TRUE(h.WaitFor([&] { return h.ends_ == 1 && !h.playing_.empty() && !h.playing_.back(); }));
  std::vector<int64_t> expected(12);
  for (int i = 0; i < 12; ++i) expected[static_cast<size_t>(i)] = i;
  EXPECT_EQ(h.indices(), expected);
  EXPECT_EQ(h.playing_, (std::vector<bool>{true, false}));
}

TEST(PacedPlayback, StepsAndSeeksMarkDiscontinuitiesAsRestarts) {
  PlaybackHarness h(20);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  h.playback().Step(1);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 2; }));
  h.playback().Step(1);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 3; }));
  h.playback().Step(-1);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 4; }));
  h.playback().Seek(15);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 5; }));
  h.playback().Seek(500);  // clamped to the last frame
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 6; }));
  EXPECT_EQ(h.indices(), (std::vector<int64_t>{0, 1, 2, 1, 15, 19}));
  EXPECT_EQ(h.restarts(), (std::vector<bool>{true, false, false, true, true, true}));
}

TEST(PacedPlayback, PauseAfterStopsOnThatFrame) {
  PlaybackHarness h(50);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  h.playback().PauseAfter(9);
  h.playback().Play();
  ASSERT_TRUE(h.WaitFor([&] { return h.playing_.size() == 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(h.indices().back(), 9);
  EXPECT_EQ(h.indices().size(), 10u);
}

TEST(PacedPlayback, LoopStartsOverWithARestart) {
  PlaybackHarness h(5);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  h.playback().SetLoop(true);
  h.playback().Play();
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() >= 12; }));
  h.playback().Pause();
  const std::vector<int64_t> indices = h.indices();
  const std::vector<bool> restarts = h.restarts();
  for (size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(indices[i], static_cast<int64_t>(i % 5));
    EXPECT_EQ(restarts[i], i % 5 == 0) << "at " << i;
  }
  EXPECT_EQ(h.ends_, 0);
}

TEST(PacedPlayback, AFrameThatDoesNotDecodePausesAndReportsIt) {
  PlaybackHarness h(10, 4);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  h.playback().Play();
  ASSERT_TRUE(h.WaitFor([&] { return !h.errors_.empty() && h.playing_.size() == 2; }));
  EXPECT_NE(h.errors_[0].find("frame 4"), std::string::npos);
  EXPECT_EQ(h.indices(), (std::vector<int64_t>{0, 1, 2, 3}));
  // Still usable: the next step reads on.
  h.playback().Step(1);
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 5; }));
  EXPECT_EQ(h.indices().back(), 5);
}

TEST(PacedPlayback, PacedPlaybackIsNotFasterThanTheRate) {
  PlaybackHarness h(9);  // 0.8 s of media at 10 fps
  ASSERT_TRUE(h.WaitFor([&] { return h.indices_.size() == 1; }));
  h.playback().SetPaced(true);
  h.playback().SetRate(4.0);
  const Clock::time_point start = Clock::now();
  h.playback().Play();
  ASSERT_TRUE(h.WaitFor([&] { return h.ends_ == 1; }));
  // Only a lower bound: a loaded machine may be slower, never faster (GUIDE §7).
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - start).count(), 0.8 / 4.0 * 0.9);
  EXPECT_EQ(h.indices().size(), 9u);
}

}  // namespace
}  // namespace lookout
