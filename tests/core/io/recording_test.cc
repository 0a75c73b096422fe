#include "core/io/recording.h"

#include "core/io/frame_index.h"
#include "core/util/check.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <sys/wait.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Dies as a crash or `kill -9` would: no destructor, no Close(), nothing flushed that was not.
void Die() { ::raise(SIGKILL); }

// Odd sizes exercise row padding in the encoder's frame buffers.
constexpr int kWidthPx = 101;
constexpr int kHeightPx = 67;
constexpr double kFps = 10.0;

// A recognisable image for (frame, side): a gradient with a block of noise, so every frame and
// both sides differ and lossy coding would show.
cv::Mat TestImage(int64_t index, int side) {
  const int i = static_cast<int>(index);
  cv::Mat image(kHeightPx, kWidthPx, CV_8UC3);
  for (int y = 0; y < kHeightPx; ++y) {
    for (int x = 0; x < kWidthPx; ++x) {
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(x * 2 + i), static_cast<uchar>(y * 3 + side * 40),
                    static_cast<uchar>((x ^ y) + i * 7));
    }
  }
  cv::RNG rng(static_cast<uint64_t>(index * 2 + side + 1));
  cv::Mat block = image(cv::Rect(static_cast<int>(index % 40), 10, 50, 40));
  rng.fill(block, cv::RNG::UNIFORM, 0, 256);
  return image;
}

// Capture times with microsecond detail, the right camera slightly later.
FrameTimes TestTimes(int64_t index) {
  const double left_time_s = 1000.0 + static_cast<double>(index) * 0.1 + 0.000123;
  return {left_time_s, left_time_s + 0.000457};
}

StereoFrame TestFrame(int64_t index) {
  StereoFrame frame;
  frame.index = index;
  frame.left = TestImage(index, 0);
  frame.right = TestImage(index, 1);
  frame.left_time_s = TestTimes(index).left_time_s;
  frame.right_time_s = TestTimes(index).right_time_s;
  return frame;
}

RecordingInfo TestInfo() {
  RecordingInfo info;
  info.source = "test:recording_test";
  info.fps = kFps;
  info.width_px = kWidthPx;
  info.height_px = kHeightPx;
  return info;
}

void WriteTestRecording(const std::string& dir, int64_t frame_count) {
  RecordingWriter writer(dir, TestInfo(), "calibration: test\n");
  for (int64_t i = 0; i < frame_count; ++i) writer.Write(TestFrame(i));
  writer.Close();
}

double MaxDifference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return cv::norm(a, b, cv::NORM_INF);
}

// Expects `frame` to be exactly what TestFrame(index) wrote.
void ExpectTestFrame(const StereoFrame& frame, int64_t index) {
  EXPECT_EQ(frame.index, index);
  EXPECT_EQ(MaxDifference(frame.left, TestImage(index, 0)), 0.0) << "left, frame " << index;
  EXPECT_EQ(MaxDifference(frame.right, TestImage(index, 1)), 0.0) << "right, frame " << index;
}

std::string ReadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const std::string& contents) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << contents;
}

// The message of the lookout::Error that `open` throws, or "" when it does not throw.
template <typename Function>
std::string ErrorMessage(Function open) {
  try {
    open();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A fresh directory under the system temp dir, removed after the test.
class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("lookout_recording_test_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++) + "_" + test->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(root_, error);
  }
  std::string Dir(const std::string& name = "rec") const { return (root_ / name).string(); }
  std::string File(const char* name, const std::string& dir_name = "rec") const {
    return (root_ / dir_name / name).string();
  }

  fs::path root_;
};

TEST_F(RecordingTest, SequentialReadIsBitExactWithTimes) {
  constexpr int64_t kFrames = 30;
  WriteTestRecording(Dir(), kFrames);

  RecordingReader reader(Dir());
  EXPECT_EQ(reader.frame_count(), kFrames);
  EXPECT_FALSE(reader.IndexWasRebuilt());
  EXPECT_TRUE(reader.warnings().empty()) << reader.warnings().front();
  StereoFrame frame;
  std::vector<StereoFrame> kept;
  for (int64_t i = 0; i < kFrames; ++i) {
    ASSERT_TRUE(reader.ReadNext(&frame)) << "frame " << i;
    ExpectTestFrame(frame, i);
    EXPECT_NEAR(frame.left_time_s, TestTimes(i).left_time_s, 1e-9);
    EXPECT_NEAR(frame.right_time_s, TestTimes(i).right_time_s, 1e-9);
    kept.push_back(frame);  // shallow copies: later reads must not overwrite them
  }
  EXPECT_FALSE(reader.ReadNext(&frame));
  for (int64_t i = 0; i < kFrames; ++i) ExpectTestFrame(kept[static_cast<size_t>(i)], i);
}

TEST_F(RecordingTest, RandomReadIsFrameExact) {
  constexpr int64_t kFrames = 60;
  WriteTestRecording(Dir(), kFrames);

  RecordingReader reader(Dir());
  std::vector<int64_t> order(kFrames);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(7);
  std::shuffle(order.begin(), order.end(), random);
  order.insert(order.end(), {kFrames - 1, 0, kFrames - 1, 5, 4, 3, 40, 41, 20});
  for (const int64_t index : order) {
    const StereoFrame frame = reader.Read(index);
    ExpectTestFrame(frame, index);
    EXPECT_NEAR(frame.left_time_s, TestTimes(index).left_time_s, 1e-9);
  }
  // ReadNext continues after the last random read.
  reader.Read(10);
  StereoFrame frame;
  ASSERT_TRUE(reader.ReadNext(&frame));
  ExpectTestFrame(frame, 11);
  reader.Seek(kFrames);
  EXPECT_FALSE(reader.ReadNext(&frame));
  EXPECT_THROW(reader.Read(kFrames), Error);
  EXPECT_THROW(reader.Read(-1), Error);
}

TEST_F(RecordingTest, FilesRoundTrip) {
  RecordingInfo info = TestInfo();
  info.fps = 29.97;
  const std::string calibration = "# rig\nleft:\n  fx: 1000.5\n";
  {
    RecordingWriter writer(Dir(), info, calibration);
    writer.WriteScenario("name: test\n");
    writer.AppendTruth(R"({"frame": 0})");
    writer.Write(TestFrame(0));
    writer.AppendTruth(R"({"frame": 1})");
    writer.Write(TestFrame(1));
    EXPECT_EQ(writer.frames_written(), 2);
    EXPECT_THROW(writer.AppendTruth("two\nlines"), Error);
  }  // the destructor closes

  RecordingReader reader(Dir());
  EXPECT_EQ(reader.info().source, info.source);
  EXPECT_EQ(reader.info().fps, 29.97);
  EXPECT_EQ(reader.info().width_px, kWidthPx);
  EXPECT_EQ(reader.info().height_px, kHeightPx);
  EXPECT_EQ(reader.info().created_utc.size(), 20u) << reader.info().created_utc;  // ...T..Z
  EXPECT_EQ(reader.frame_count(), 2);
  EXPECT_EQ(ReadFile(reader.CalibrationPath()), calibration);
  EXPECT_TRUE(reader.HasTruth());
  EXPECT_EQ(ReadFile(reader.TruthPath()), "{\"frame\": 0}\n{\"frame\": 1}\n");
  EXPECT_EQ(ReadFile(File(recording_files::kScenario)), "name: test\n");
  EXPECT_THAT(ReadFile(File(recording_files::kInfo)), HasSubstr("format_version: 1"));
  EXPECT_THAT(ReadFile(File(recording_files::kInfo)), HasSubstr("fps: 29.97\n"));
  EXPECT_EQ(ReadFile(File(recording_files::kFrames)), std::string(kFrameIndexHeader) + "\n" +
                                                          "0,1000.000123,1000.000580\n" +
                                                          "1,1000.100123,1000.100580\n");
}

TEST_F(RecordingTest, EmptyRecordingHasNoFrames) {
  WriteTestRecording(Dir(), 0);
  RecordingReader reader(Dir());
  EXPECT_EQ(reader.frame_count(), 0);
  EXPECT_FALSE(reader.HasTruth());
  StereoFrame frame;
  EXPECT_FALSE(reader.ReadNext(&frame));
  EXPECT_THROW(reader.Read(0), Error);
}

TEST_F(RecordingTest, WriterRejectsBadFramesAndWritesAfterClose) {
  RecordingWriter writer(Dir(), TestInfo(), "");
  StereoFrame frame = TestFrame(0);
  frame.right = cv::Mat(kHeightPx, kWidthPx + 1, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THAT(ErrorMessage([&] { writer.Write(frame); }), HasSubstr("right image"));
  frame = TestFrame(0);
  frame.left = cv::Mat(kHeightPx, kWidthPx, CV_8UC1, cv::Scalar::all(0));
  EXPECT_THAT(ErrorMessage([&] { writer.Write(frame); }), HasSubstr("CV_8UC3"));
  writer.Write(TestFrame(0));
  writer.Close();
  EXPECT_THAT(ErrorMessage([&] { writer.Write(TestFrame(1)); }), HasSubstr("closed"));
  EXPECT_EQ(RecordingReader(Dir()).frame_count(), 1);
}

TEST_F(RecordingTest, WriterNamesADirectoryItCannotCreate) {
  WriteFile(Dir("plain_file"), "not a directory");
  const std::string dir = Dir("plain_file") + "/rec";
  EXPECT_THAT(ErrorMessage([&] { RecordingWriter writer(dir, TestInfo(), ""); }), HasSubstr(dir));
}

// --- A killed writer ------------------------------------------------------------------------

// Runs `body` in a child process, which must end by Die(); the parent waits for it.
template <typename Function>
void RunInChild(Function body) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0) << "fork failed";
  if (pid == 0) {
    try {
      body();
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);  // body() returned without dying
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
}

TEST_F(RecordingTest, KilledWriterKeepsEveryWrittenFrame) {
  // Fewer frames than OpenCV's 12-frame keyframe interval, which cv::VideoWriter would lose.
  constexpr int64_t kFrames = 7;
  const std::string dir = Dir();
  RunInChild([&] {
    RecordingWriter writer(dir, TestInfo(), "calibration: test\n");
    for (int64_t i = 0; i < kFrames; ++i) writer.Write(TestFrame(i));
    Die();  // inside the writer's scope
  });

  RecordingReader reader(dir);
  ASSERT_EQ(reader.frame_count(), kFrames);
  // frames.csv is flushed after both videos, so it is complete and keeps the real times.
  EXPECT_FALSE(reader.IndexWasRebuilt());
  EXPECT_THAT(reader.warnings(), ::testing::Contains(HasSubstr("not closed properly")));
  StereoFrame frame;
  for (int64_t i = 0; i < kFrames; ++i) {
    ASSERT_TRUE(reader.ReadNext(&frame));
    ExpectTestFrame(frame, i);
    EXPECT_NEAR(frame.left_time_s, TestTimes(i).left_time_s, 1e-9);
  }
  EXPECT_FALSE(reader.ReadNext(&frame));
  // An unfinalised file has no cues; random access still lands exactly.
  for (const int64_t index : {5, 2, 6, 0, 3}) ExpectTestFrame(reader.Read(index), index);
}

TEST_F(RecordingTest, WriterKilledBeforeTheFirstFrameLeavesAnEmptyRecording) {
  const std::string dir = Dir();
  RunInChild([&] {
    RecordingWriter writer(dir, TestInfo(), "calibration: test\n");
    Die();
  });
  RecordingReader reader(dir);
  EXPECT_EQ(reader.frame_count(), 0);
  EXPECT_EQ(ReadFile(reader.CalibrationPath()), "calibration: test\n");
}

// Starts a writer in a child process and SIGKILLs it once it has written `frames` pairs and
// then `delay_us` more microseconds: wherever it is in a Write() by then. Returns the pairs it
// had written (Write() returned) when it died.
int64_t KillWriterWhileWriting(const std::string& dir, int64_t frames, int delay_us) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::close(ready[0]);
    try {
      RecordingWriter writer(dir, TestInfo(), "calibration: test\n");
      for (int64_t i = 0;; ++i) {
        writer.Write(TestFrame(i % 200));
        const char done = 1;
        if (::write(ready[1], &done, 1) != 1) ::_exit(5);
      }
    } catch (...) {
      ::_exit(3);
    }
  }
  ::close(ready[1]);
  int64_t written = 0;
  char done = 0;
  while (written < frames && ::read(ready[0], &done, 1) == 1) ++written;
  std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
  ::kill(pid, SIGKILL);
  while (::read(ready[0], &done, 1) == 1) ++written;  // those that finished before the kill
  ::close(ready[0]);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFSIGNALED(status)) return -1;
  return written;
}

// Every pair a killed writer had written is there and decodes, with its times.
void ExpectEveryWrittenFrame(const std::string& dir, int64_t written) {
  RecordingReader reader(dir);
  ASSERT_GE(reader.frame_count(), written);
  StereoFrame frame;
  int64_t read = 0;
  while (reader.ReadNext(&frame)) {
    ExpectTestFrame(frame, read);
    // Times are the written ones, or continue at 1 / fps where the index was cut.
    if (!reader.IndexWasRebuilt() || read < reader.frame_count() - 1) {
      EXPECT_NEAR(frame.left_time_s, TestTimes(read).left_time_s, 1e-9);
    }
    ++read;
  }
  EXPECT_EQ(read, reader.frame_count());
}

TEST_F(RecordingTest, KilledWhileWritingKeepsAllFramesBeforeTheKill) {
  const int64_t written = KillWriterWhileWriting(Dir(), 20, 0);
  ASSERT_GE(written, 20);
  ExpectEveryWrittenFrame(Dir(), written);
}

TEST_F(RecordingTest, KilledAtFiftyMomentsKeepsEveryFrameWritten) {
  // Issue 25, fault injection: SIGKILL after 1 to 30 pairs and 0 to 20 ms more, so it lands
  // anywhere in a Write(): in a video's cluster, between the videos, in frames.csv's line.
  std::mt19937 random(25);
  for (int kill = 0; kill < 50; ++kill) {
    const std::string dir = Dir() + "_" + std::to_string(kill);
    const int64_t frames = 1 + static_cast<int64_t>(random() % 30);
    const int delay_us = static_cast<int>(random() % 20000);
    const int64_t written = KillWriterWhileWriting(dir, frames, delay_us);
    ASSERT_GE(written, frames) << "kill " << kill;
    SCOPED_TRACE("kill " + std::to_string(kill) + " after " + std::to_string(written) +
                 " pairs and " + std::to_string(delay_us) + " us");
    ExpectEveryWrittenFrame(dir, written);
    fs::remove_all(dir);
  }
}

TEST_F(RecordingTest, MissingFrameIndexIsRebuilt) {
  constexpr int64_t kFrames = 12;
  WriteTestRecording(Dir(), kFrames);
  fs::remove(File(recording_files::kFrames));

  RecordingReader reader(Dir());
  EXPECT_TRUE(reader.IndexWasRebuilt());
  EXPECT_THAT(reader.warnings(), ::testing::Contains(HasSubstr("frames.csv")));
  ASSERT_EQ(reader.frame_count(), kFrames);
  for (int64_t i = 0; i < kFrames; ++i) {
    const StereoFrame frame = reader.Read(i);
    ExpectTestFrame(frame, i);
    EXPECT_DOUBLE_EQ(frame.left_time_s, static_cast<double>(i) / kFps);
    EXPECT_DOUBLE_EQ(frame.right_time_s, static_cast<double>(i) / kFps);
  }
}

TEST_F(RecordingTest, CutLastIndexLineIsRebuilt) {
  constexpr int64_t kFrames = 10;
  WriteTestRecording(Dir(), kFrames);
  std::string csv = ReadFile(File(recording_files::kFrames));
  csv.resize(csv.size() - 8);  // "9,1000.900123,1000.90" without its end
  WriteFile(File(recording_files::kFrames), csv);

  RecordingReader reader(Dir());
  EXPECT_TRUE(reader.IndexWasRebuilt());
  ASSERT_EQ(reader.frame_count(), kFrames);
  StereoFrame frame;
  for (int64_t i = 0; i < kFrames; ++i) {
    ASSERT_TRUE(reader.ReadNext(&frame));
    ExpectTestFrame(frame, i);
    // Rows before the cut keep their times; the cut one continues at 1 / fps.
    const double expected_s = i < kFrames - 1 ? TestTimes(i).left_time_s
                                              : TestTimes(kFrames - 2).left_time_s + 1.0 / kFps;
    EXPECT_NEAR(frame.left_time_s, expected_s, 1e-9) << "frame " << i;
  }
}

TEST_F(RecordingTest, TruncatedIndexIsRebuiltForTheMissingFrames) {
  constexpr int64_t kFrames = 10;
  WriteTestRecording(Dir(), kFrames);
  // Keep the header and the first four rows, whole lines.
  const std::string csv = ReadFile(File(recording_files::kFrames));
  size_t end = 0;
  for (int line = 0; line < 5; ++line) end = csv.find('\n', end) + 1;
  WriteFile(File(recording_files::kFrames), csv.substr(0, end));

  RecordingReader reader(Dir());
  EXPECT_TRUE(reader.IndexWasRebuilt());
  EXPECT_THAT(reader.warnings(), ::testing::Contains(HasSubstr("lists 4 of 10 frames")));
  ASSERT_EQ(reader.frame_count(), kFrames);
  EXPECT_NEAR(reader.Read(3).left_time_s, TestTimes(3).left_time_s, 1e-9);
  EXPECT_NEAR(reader.Read(4).left_time_s, TestTimes(3).left_time_s + 0.1, 1e-9);
  EXPECT_NEAR(reader.Read(9).right_time_s, TestTimes(3).right_time_s + 0.6, 1e-9);
  ExpectTestFrame(reader.Read(9), 9);
}

TEST_F(RecordingTest, OneUnpairedLastFrameIsDroppedWithAWarning) {
  WriteTestRecording(Dir(), 8);
  WriteTestRecording(Dir("shorter"), 7);
  fs::copy_file(File(recording_files::kRightVideo, "shorter"), File(recording_files::kRightVideo),
                fs::copy_options::overwrite_existing);

  RecordingReader reader(Dir());
  EXPECT_EQ(reader.frame_count(), 7);
  EXPECT_THAT(reader.warnings(), ::testing::Contains(HasSubstr("one frame more")));
  ExpectTestFrame(reader.Read(6), 6);
}

// --- Bad input: each error names the file ---------------------------------------------------

TEST_F(RecordingTest, MissingDirectoryIsNamed) {
  const std::string dir = Dir("does_not_exist");
  const std::string message = ErrorMessage([&] { RecordingReader reader(dir); });
  EXPECT_THAT(message, HasSubstr(dir));
  EXPECT_THAT(message, HasSubstr("does not exist"));
}

TEST_F(RecordingTest, MissingLeftVideoIsNamed) {
  WriteTestRecording(Dir(), 3);
  fs::remove(File(recording_files::kLeftVideo));
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr(File(recording_files::kLeftVideo)));
  EXPECT_THAT(message, HasSubstr("missing"));
}

TEST_F(RecordingTest, GarbageVideoIsNamed) {
  WriteTestRecording(Dir(), 3);
  std::string garbage(100000, '\0');
  std::mt19937 random(3);
  for (char& c : garbage) c = static_cast<char>(random() & 0xff);
  WriteFile(File(recording_files::kRightVideo), garbage);
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr(File(recording_files::kRightVideo)));
}

TEST_F(RecordingTest, InfoWithoutFpsNamesFileAndField) {
  WriteTestRecording(Dir(), 3);
  WriteFile(File(recording_files::kInfo),
            "format_version: 1\nsource: test\nwidth_px: 101\nheight_px: 67\n");
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr("recording.yaml"));
  EXPECT_THAT(message, HasSubstr("fps"));
}

TEST_F(RecordingTest, MalformedInfoIsNamed) {
  WriteTestRecording(Dir(), 3);
  WriteFile(File(recording_files::kInfo), "format_version: 1\nfps: [10\n");
  EXPECT_THAT(ErrorMessage([&] { RecordingReader reader(Dir()); }),
              HasSubstr(File(recording_files::kInfo)));
  WriteFile(File(recording_files::kInfo),
            "format_version: 1\nfps: ten\nwidth_px: 101\nheight_px: 67\n");
  EXPECT_THAT(ErrorMessage([&] { RecordingReader reader(Dir()); }), HasSubstr("fps"));
  WriteFile(File(recording_files::kInfo),
            "format_version: 2\nfps: 10\nwidth_px: 101\nheight_px: 67\n");
  EXPECT_THAT(ErrorMessage([&] { RecordingReader reader(Dir()); }), HasSubstr("format_version"));
  fs::remove(File(recording_files::kInfo));
  EXPECT_THAT(ErrorMessage([&] { RecordingReader reader(Dir()); }),
              HasSubstr(File(recording_files::kInfo)));
}

TEST_F(RecordingTest, InfoSizeDifferentFromVideoIsNamed) {
  WriteTestRecording(Dir(), 3);
  WriteFile(File(recording_files::kInfo),
            "format_version: 1\nfps: 10\nwidth_px: 640\nheight_px: 480\n");
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr(File(recording_files::kLeftVideo)));
  EXPECT_THAT(message, HasSubstr("640x480"));
}

TEST_F(RecordingTest, MismatchedLeftRightCountsNameBothFiles) {
  WriteTestRecording(Dir(), 10);
  WriteTestRecording(Dir("shorter"), 6);
  fs::copy_file(File(recording_files::kRightVideo, "shorter"), File(recording_files::kRightVideo),
                fs::copy_options::overwrite_existing);
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr(File(recording_files::kLeftVideo)));
  EXPECT_THAT(message, HasSubstr(File(recording_files::kRightVideo)));
  EXPECT_THAT(message, HasSubstr("10"));
  EXPECT_THAT(message, HasSubstr("6"));
}

TEST_F(RecordingTest, FrameThatDoesNotDecodeNamesFileAndFrame) {
  constexpr int64_t kFrames = 10;
  WriteTestRecording(Dir(), kFrames);
  // Cut the right video in the middle of its last frames: the header still promises 10.
  const std::string right_path = File(recording_files::kRightVideo);
  const auto size = fs::file_size(right_path);
  fs::resize_file(right_path, size - size / 4);

  RecordingReader reader(Dir());
  StereoFrame frame;
  std::string message;
  int64_t decoded = 0;
  try {
    while (reader.ReadNext(&frame)) ++decoded;
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_LT(decoded, kFrames);
  EXPECT_THAT(message, HasSubstr(right_path));
  EXPECT_THAT(message, HasSubstr("frame " + std::to_string(decoded)));
}

TEST_F(RecordingTest, DroppedFrameInsideAVideoNamesFileAndFrame) {
  // Damage that makes the demuxer skip a frame would pair images of different times; the
  // reader checks each frame's time. ffmpeg's noise filter drops one frame without re-encoding.
  // NOLINTNEXTLINE(concurrency-mt-unsafe): the test is single-threaded
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "needs ffmpeg";
  WriteTestRecording(Dir(), 8);
  const std::string left_path = File(recording_files::kLeftVideo);
  const std::string dropped_path = File("dropped.mkv");
  const std::string command = "ffmpeg -v error -y -i '" + left_path +
                              "' -c copy -bsf:v 'noise=drop=eq(n\\,3)' '" + dropped_path + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;  // NOLINT(concurrency-mt-unsafe)
  fs::rename(dropped_path, left_path);

  RecordingReader reader(Dir());
  for (int64_t i = 0; i < 3; ++i) ExpectTestFrame(reader.Read(i), i);
  const std::string message = ErrorMessage([&] { reader.Read(3); });
  EXPECT_THAT(message, HasSubstr(left_path));
  EXPECT_THAT(message, HasSubstr("frame 3 "));
}

TEST_F(RecordingTest, ForeignFrameIndexIsNamed) {
  WriteTestRecording(Dir(), 3);
  WriteFile(File(recording_files::kFrames), "frame,t\n0,0.0\n");
  const std::string message = ErrorMessage([&] { RecordingReader reader(Dir()); });
  EXPECT_THAT(message, HasSubstr(File(recording_files::kFrames)));
  EXPECT_THAT(message, HasSubstr("header"));
}

}  // namespace
}  // namespace lookout
