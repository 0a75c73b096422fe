#include "core/live/live_stereo_source.h"

#include <thread>

#include "fake_camera.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using Clock = std::chrono::steady_clock;
using testing::FakeCameraPlan;
using testing::FakeCameraState;

LiveOptions FakeOptions() {
  LiveOptions options;
  options.left = "fake-left";
  options.right = "fake-right";
  options.lost_after_s = 0.3;
  options.reconnect.first_retry_s = 0.05;
  options.reconnect.max_retry_s = 0.2;
  return options;
}

// Two 20 fps cameras, the right 15 ms behind: pairs of the same instant, numbered in order,
// and the measured offset is the 15 ms.
TEST(LiveStereoSource, PairsTwoCamerasAndMeasuresTheirOffset) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState left_state, right_state;
  FakeCameraPlan left, right;
  right.phase_s = 0.015;
  LiveStereoSource source(FakeOptions(), testing::FakeOpener(left, &left_state, epoch),
                          testing::FakeOpener(right, &right_state, epoch));
  int64_t expected_index = 0;
  for (int i = 0; i < 30; ++i) {
    StereoFrame frame;
    ASSERT_TRUE(source.NextFor(&frame, std::chrono::milliseconds(2000)));
    EXPECT_EQ(frame.index, expected_index++);
    ASSERT_FALSE(frame.left.empty());
    ASSERT_FALSE(frame.right.empty());
    // The fakes paint image k with grey k: partners carry the same value.
    EXPECT_EQ(frame.left.at<cv::Vec3b>(0, 0), frame.right.at<cv::Vec3b>(0, 0));
  }
  const LiveStatus status = source.status();
  EXPECT_NEAR(status.pairing.offset_s, 0.015, 0.005);
  EXPECT_NEAR(status.pairing.period_s[0], 0.05, 0.003);
  EXPECT_EQ(status.cameras[0].state, CameraState::kStreaming);
  EXPECT_EQ(status.cameras[1].name, "right");
  source.Stop();
  StereoFrame frame;
  EXPECT_FALSE(source.Next(&frame));
}

// The right camera unplugged: the left images go on alone (right side empty) within
// lost_after_s, the status names the lost camera, and pairs come back once it returns.
TEST(LiveStereoSource, ShowsTheOtherCameraWhileOneIsLost) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState left_state, right_state;
  FakeCameraPlan plan;
  LiveStereoSource source(FakeOptions(), testing::FakeOpener(plan, &left_state, epoch),
                          testing::FakeOpener(plan, &right_state, epoch));
  StereoFrame frame;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(source.NextFor(&frame, std::chrono::milliseconds(2000)));
  right_state.unplugged = true;
  const auto unplugged_at = Clock::now();
  bool single = false;
  while (!single && Clock::now() - unplugged_at < std::chrono::seconds(3)) {
    ASSERT_TRUE(source.NextFor(&frame, std::chrono::milliseconds(2000)));
    single = frame.right.empty();
    if (single) {
      EXPECT_FALSE(frame.left.empty());
    }
  }
  ASSERT_TRUE(single);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - unplugged_at).count(), 0.6);
  EXPECT_EQ(source.status().cameras[1].state, CameraState::kLost);
  EXPECT_EQ(source.status().cameras[0].state, CameraState::kStreaming);
  // The display keeps moving at the left camera's rate.
  const int64_t before = frame.index;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_GE(source.status().single_frames, 8);

  right_state.unplugged = false;
  bool paired = false;
  while (!paired && Clock::now() - unplugged_at < std::chrono::seconds(5)) {
    ASSERT_TRUE(source.NextFor(&frame, std::chrono::milliseconds(2000)));
    paired = !frame.left.empty() && !frame.right.empty();
  }
  EXPECT_TRUE(paired);
  EXPECT_GT(frame.index, before);
  EXPECT_EQ(source.status().cameras[1].reconnects, 1);
}

// Neither camera there: Next() waits, status says why, Stop() still ends it promptly.
TEST(LiveStereoSource, CamerasThatDoNotOpenAreReportedAndRetried) {
  const Clock::time_point epoch = Clock::now();
  FakeCameraState left_state, right_state;
  left_state.unplugged = right_state.unplugged = true;
  FakeCameraPlan plan;
  LiveStereoSource source(FakeOptions(), testing::FakeOpener(plan, &left_state, epoch),
                          testing::FakeOpener(plan, &right_state, epoch));
  StereoFrame frame;
  EXPECT_FALSE(source.NextFor(&frame, std::chrono::milliseconds(300)));
  const LiveStatus status = source.status();
  for (const CameraStatus& camera : status.cameras) {
    EXPECT_EQ(camera.state, CameraState::kLost);
    EXPECT_NE(camera.error.find("not there"), std::string::npos);
  }
  EXPECT_GE(left_state.opens.load(), 2);
  const auto stop_at = Clock::now();
  source.Stop();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - stop_at).count(), 0.5);
}

TEST(LiveStereoSource, BadSpecsAndOptionsSayWhatIsWrong) {
  LiveOptions options;
  options.left = "v4l2:///dev/video0";
  options.right = "carrier-pigeon";
  try {
    LiveStereoSource source(options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("carrier-pigeon"), std::string::npos) << e.what();
  }
  options.right = "rtsp://127.0.0.1:9/x";
  options.lost_after_s = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
