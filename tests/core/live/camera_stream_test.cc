#include "core/live/camera_stream.h"

#include <atomic>
#include <thread>

#include "fake_camera.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using Clock = std::chrono::steady_clock;
using testing::FakeCameraPlan;
using testing::FakeCameraState;

ReconnectOptions FastRetry() {
  ReconnectOptions retry;
  retry.first_retry_s = 0.05;
  retry.max_retry_s = 0.4;
  return retry;
}

// Waits up to `timeout_s` for `done`.
template <typename Done>
bool WaitFor(Done done, double timeout_s = 5.0) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(timeout_s));
  while (Clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

TEST(CameraStream, StampsImagesWithTheLiveClockAndMeasuresTheRate) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState state;
  FakeCameraPlan plan;
  plan.fps = 25.0;
  std::atomic<int> images{0};
  std::atomic<double> last_time{-1.0};
  CameraStream stream(
      "left", "fake", testing::FakeOpener(plan, &state, epoch),
      [&](TimedImage&& image) {
        EXPECT_GT(image.time_s, last_time.load());
        last_time = image.time_s;
        ++images;
      },
      FastRetry(), epoch);
  std::this_thread::sleep_for(std::chrono::milliseconds(2200));
  const CameraStatus status = stream.status();
  EXPECT_EQ(status.state, CameraState::kStreaming);
  EXPECT_NEAR(status.fps, 25.0, 2.0);
  EXPECT_NEAR(images.load(), 55, 4);  // 2.2 s at 25 fps
  EXPECT_EQ(status.frames, images.load());
  stream.Stop();
  EXPECT_EQ(stream.status().state, CameraState::kStopped);
}

// An open that fails twice: lost with the opener's message, retried, then streaming.
TEST(CameraStream, RetriesAFailedOpenWithBackOff) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState state;
  FakeCameraPlan plan;
  plan.fail_opens = 2;
  std::atomic<int> images{0};
  CameraStream stream(
      "right", "fake", testing::FakeOpener(plan, &state, epoch), [&](TimedImage&&) { ++images; },
      FastRetry(), epoch);
  ASSERT_TRUE(WaitFor([&] { return stream.status().state == CameraState::kLost; }));
  EXPECT_NE(stream.status().error.find("fake camera: not there"), std::string::npos);
  ASSERT_TRUE(WaitFor([&] { return images.load() > 3; }));
  EXPECT_EQ(state.opens.load(), 3);
  // Back-off 0.05 then 0.1 s: streaming after about 0.15 s, well before a second.
  EXPECT_LT(stream.status().since_s, 1.0);
  EXPECT_EQ(stream.status().reconnects, 0);  // never streamed before: not a reconnection
}

// A camera unplugged while streaming and plugged in again: lost since the moment it went,
// retried while away, streaming again afterwards, counted as one reconnection.
TEST(CameraStream, ReconnectsAStreamThatStops) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState state;
  FakeCameraPlan plan;
  std::atomic<int> images{0};
  CameraStream stream(
      "left", "fake", testing::FakeOpener(plan, &state, epoch), [&](TimedImage&&) { ++images; },
      FastRetry(), epoch);
  ASSERT_TRUE(WaitFor([&] { return images.load() >= 5; }));
  const double unplugged_at = std::chrono::duration<double>(Clock::now() - epoch).count();
  state.unplugged = true;
  ASSERT_TRUE(WaitFor([&] { return stream.status().state == CameraState::kLost; }));
  EXPECT_NEAR(stream.status().since_s, unplugged_at, 0.1);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const int opens_while_away = state.opens.load();
  EXPECT_GE(opens_while_away, 3);  // 0.05, 0.1, 0.2, 0.4 ... s back-off
  EXPECT_LE(opens_while_away, 6);  // ... but not hammering the camera
  EXPECT_EQ(stream.status().state, CameraState::kLost);
  EXPECT_GT(stream.status().retry_in_s, 0.0);
  state.unplugged = false;
  const int before = images.load();
  ASSERT_TRUE(WaitFor([&] { return images.load() > before + 3; }));
  EXPECT_EQ(stream.status().state, CameraState::kStreaming);
  EXPECT_EQ(stream.status().reconnects, 1);
}

TEST(CameraStream, BadReconnectOptionsAreRejected) {
  ReconnectOptions options;
  options.first_retry_s = 0.0;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.max_retry_s = 0.1;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
