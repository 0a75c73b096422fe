#include "core/live/source_spec.h"

#include "core/live/frame_grabber.h"
#include "core/util/check.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

std::string ErrorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SourceSpec, ParsesEachKind) {
  SourceSpec v4l2 = ParseSourceSpec("v4l2:///dev/video2?width=1920&height=1080&fps=10");
  EXPECT_EQ(v4l2.kind, SourceKind::kV4l2);
  EXPECT_EQ(v4l2.target, "/dev/video2");
  EXPECT_EQ(v4l2.params.at("width"), "1920");
  EXPECT_EQ(v4l2.params.at("fps"), "10");
  EXPECT_EQ(ParseSourceSpec("rtsp://10.0.0.5:554/stream1").kind, SourceKind::kRtsp);
  const SourceSpec gst = ParseSourceSpec("gst:videotestsrc ! videoconvert");
  EXPECT_EQ(gst.kind, SourceKind::kGstreamer);
  EXPECT_EQ(gst.target, "videotestsrc ! videoconvert");
  EXPECT_EQ(ParseSourceSpec("file:/data/left.mkv").target, "/data/left.mkv");
  EXPECT_EQ(ParseSourceSpec("file:///data/left.mkv").target, "/data/left.mkv");
  EXPECT_EQ(ParseSourceSpec("http://cam/video.mjpg").kind, SourceKind::kFfmpeg);
  EXPECT_EQ(ParseSourceSpec("ffmpeg:rtsp://cam/x").target, "rtsp://cam/x");
}

TEST(SourceSpec, BadSpecsSayWhatIsWrong) {
  EXPECT_NE(ErrorOf([] { ParseSourceSpec(""); }).find("empty"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("camera1"); }).find("'camera1': unknown kind"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("v4l2://video0"); }).find("device path"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("v4l2:///dev/video0?exposure=3"); }).find("exposure"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("v4l2:///dev/video0?width=big"); }).find("number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("gst:"); }).find("nothing after"), std::string::npos);
  // Found by fuzzing (tests/fuzz/findings/source_spec): digits and dots that are no number,
  // and a control character, which also emptied the message when it was a NUL.
  EXPECT_NE(ErrorOf([] { ParseSourceSpec("v4l2:///dev/video0?fps=."); }).find("number"),
            std::string::npos);
  const std::string with_nul("rtsp://cam\0era/1", 16);
  EXPECT_NE(ErrorOf([&] { ParseSourceSpec(with_nul); }).find("'rtsp://cam\\x00era/1': a control"),
            std::string::npos);
}

TEST(FrameGrabber, AMissingDeviceIsNamed) {
  const std::string message =
      ErrorOf([] { OpenGrabber(ParseSourceSpec("v4l2:///dev/video97"), {}); });
  EXPECT_NE(message.find("/dev/video97"), std::string::npos) << message;
  EXPECT_NE(message.find("no such device"), std::string::npos) << message;
}

TEST(FrameGrabber, AMissingFileAndANonVideoAreNamed) {
  EXPECT_NE(ErrorOf([] {
              OpenGrabber(ParseSourceSpec("file:/nonexistent/left.mkv"), {});
            }).find("no such file /nonexistent/left.mkv"),
            std::string::npos);
  const std::string not_video =
      ErrorOf([] { OpenGrabber(ParseSourceSpec("file:/etc/hostname"), {}); });
  EXPECT_NE(not_video.find("does not open as a video"), std::string::npos) << not_video;
}

// Nothing listens on port 9 of loopback: the open fails at once with a message naming it.
TEST(FrameGrabber, AnRtspServerThatIsNotThereIsNamed) {
  const std::string message =
      ErrorOf([] { OpenGrabber(ParseSourceSpec("rtsp://127.0.0.1:9/left"), {}); });
  EXPECT_NE(message.find("rtsp://127.0.0.1:9/left"), std::string::npos) << message;
  EXPECT_NE(message.find("no stream"), std::string::npos) << message;
}

TEST(FrameGrabber, AGstreamerPipelineIsACamera) {
  auto grabber = OpenGrabber(
      ParseSourceSpec(
          "gst:videotestsrc is-live=true num-buffers=3 ! video/x-raw,width=64,height=48"),
      {});
  cv::Mat image;
  int images = 0;
  while (grabber->Grab(&image)) {
    EXPECT_EQ(image.size(), cv::Size(64, 48));
    EXPECT_EQ(image.type(), CV_8UC3);
    ++images;
  }
  EXPECT_EQ(images, 3);
}

TEST(FrameGrabber, RtspPipelineCarriesTheOptions) {
  GrabberOptions options;
  options.rtsp_latency_ms = 60;
  options.rtsp_over_tcp = false;
  const std::string pipeline = RtspPipeline("rtsp://h/s", options);
  EXPECT_NE(pipeline.find("location=\"rtsp://h/s\" latency=60 protocols=udp"), std::string::npos)
      << pipeline;
  options.stall_timeout_s = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace lookout
