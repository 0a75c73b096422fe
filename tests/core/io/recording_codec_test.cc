// The video codecs a recording can be written in (RecordingInfo::video_codec): each reads
// back frame-exactly, lossless ones bit-exactly, H.264 within a few grey levels.
#include "core/io/recording.h"
#include "core/util/check.h"

#include <filesystem>
#include <ostream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

// A sea-and-sky image with a ship and fine texture, different per frame and side.
cv::Mat SceneImage(int index, int side) {
  cv::Mat image(120, 160, CV_8UC3);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const bool sky = r < 50;
      image.at<cv::Vec3b>(r, c) =
          sky ? cv::Vec3b(200 - r, 170 - r / 2, 140) : cv::Vec3b(90 + (c * 7 + r * 3) % 23, 70, 40);
    }
  }
  cv::rectangle(image, cv::Rect(40 + index * 2 + side * 5, 40, 30, 12), cv::Scalar(30, 30, 200),
                -1);
  return image;
}

struct CodecCase {
  const char* codec;
  double max_mean_error;  // grey levels, over all channels
};
// Names the case in test listings (instead of its bytes).
void PrintTo(const CodecCase& c, std::ostream* out) { *out << c.codec; }

class RecordingCodecTest : public ::testing::TestWithParam<CodecCase> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lookout_recording_codec_" + std::to_string(::getpid()) + "_" + GetParam().codec);
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(RecordingCodecTest, ReadsBackEveryFrame) {
  RecordingInfo info;
  info.fps = 10.0;
  info.width_px = 160;
  info.height_px = 120;
  info.video_codec = GetParam().codec;
  constexpr int kFrames = 12;
  {
    RecordingWriter writer(dir_.string(), info, "calibration: test\n");
    for (int i = 0; i < kFrames; ++i) {
      StereoFrame frame;
      frame.left = SceneImage(i, 0);
      frame.right = SceneImage(i, 1);
      frame.left_time_s = frame.right_time_s = i / info.fps;
      writer.Write(frame);
    }
  }
  RecordingReader reader(dir_.string());
  EXPECT_EQ(reader.info().video_codec, GetParam().codec);
  ASSERT_EQ(reader.frame_count(), kFrames);
  // Random access lands on the right frame (every frame is a keyframe).
  for (int i : {7, 2, 11, 0}) {
    const StereoFrame frame = reader.Read(i);
    for (int side = 0; side < 2; ++side) {
      cv::Mat difference;
      cv::absdiff(side == 0 ? frame.left : frame.right, SceneImage(i, side), difference);
      EXPECT_LE(cv::mean(difference.reshape(1))[0], GetParam().max_mean_error)
          << GetParam().codec << " frame " << i << " side " << side;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Codecs, RecordingCodecTest,
                         ::testing::Values(CodecCase{"ffv1", 0.0}, CodecCase{"utvideo", 0.0},
                                           CodecCase{"h264", 1.5}),
                         [](const auto& info) { return std::string(info.param.codec); });

TEST(RecordingCodec, AnUnknownCodecIsNamed) {
  RecordingInfo info;
  info.width_px = info.height_px = 16;
  info.video_codec = "divx";
  try {
    RecordingWriter writer((fs::temp_directory_path() / "lookout_codec_divx").string(), info, "");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'divx'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lookout
