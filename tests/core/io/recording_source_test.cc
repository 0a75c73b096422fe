#include "core/io/recording_source.h"

#include "core/util/check.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

// Frame i has every pixel of its left image at i and of its right image at 100 + i.
std::string WriteRecording(int frame_count) {
  static std::atomic<int> counter{0};
  std::string dir =
      (fs::temp_directory_path() / ("lookout_recording_source_test_" + std::to_string(::getpid()) +
                                    "_" + std::to_string(counter++)))
          .string();
  fs::remove_all(dir);
  RecordingInfo info;
  info.fps = 5.0;
  info.width_px = 32;
  info.height_px = 24;
  RecordingWriter writer(dir, info, "");
  for (int i = 0; i < frame_count; ++i) {
    StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(i));
    frame.right = cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(100 + i));
    frame.left_time_s = frame.right_time_s = 0.2 * i;
    writer.Write(frame);
  }
  return dir;
}

TEST(RecordingSource, PlaysAndSeeks) {
  const std::string dir = WriteRecording(6);
  std::unique_ptr<FrameSource> source = std::make_unique<RecordingSource>(dir);
  EXPECT_EQ(source->FrameCount(), 6);
  EXPECT_THAT(source->Describe(), ::testing::HasSubstr(dir));
  EXPECT_THAT(source->Describe(), ::testing::HasSubstr("6 frames"));

  StereoFrame frame;
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(source->Next(&frame));
    EXPECT_EQ(frame.index, i);
    EXPECT_EQ(frame.left.at<cv::Vec3b>(5, 5)[0], i);
    EXPECT_EQ(frame.right.at<cv::Vec3b>(5, 5)[2], 100 + i);
  }
  EXPECT_FALSE(source->Next(&frame));

  ASSERT_TRUE(source->Seek(2));
  ASSERT_TRUE(source->Next(&frame));
  EXPECT_EQ(frame.index, 2);
  EXPECT_EQ(frame.left.at<cv::Vec3b>(0, 0)[1], 2);
  EXPECT_THROW(source->Seek(7), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lookout
