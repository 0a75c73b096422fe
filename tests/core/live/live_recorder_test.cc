#include "core/live/live_recorder.h"

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/util/check.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;

constexpr double kFps = 10.0;

class LiveRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lookout_live_recorder_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static RecordingInfo Info() {
    RecordingInfo info;
    info.source = "test:live_recorder";
    info.fps = kFps;
    info.width_px = 64;
    info.height_px = 48;
    return info;
  }
  // Pair k on the live clock, starting at 12.5 s (the recording starts its times at 0).
  static StereoFrame Pair(int k) {
    StereoFrame frame;
    frame.left = cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(k % 256));
    frame.right = cv::Mat(48, 64, CV_8UC3, cv::Scalar::all((k + 7) % 256));
    frame.left_time_s = 12.5 + k / kFps;
    frame.right_time_s = frame.left_time_s + 0.004;
    return frame;
  }
  // Submits pairs at the camera rate, as a live source would.
  static void SubmitPaced(LiveRecorder* recorder, int first, int count) {
    for (int k = first; k < first + count; ++k) {
      recorder->Submit(Pair(k));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  // Waits for the writer to take what was submitted (bounded by a count, never a time
  // assertion): on a loaded machine it starts late.
  static void WaitForWriter(const LiveRecorder& recorder) {
    for (int i = 0; i < 3000 && recorder.status().recording && recorder.status().backlog > 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  // No pair dropped however late the writer starts: these tests are about what is written;
  // dropping has its own test (ABurstBeyondTheBacklogIsDroppedNotWaitedFor).
  static RecorderOptions Patient() {
    RecorderOptions options;
    options.max_backlog_s = 60.0;  // the most RecorderOptions allows
    return options;
  }

  std::string dir() const { return dir_.string(); }
  fs::path dir_;
};

TEST_F(LiveRecorderTest, WritesEveryPairWithTimesFromTheFirst) {
  {
    LiveRecorder recorder(dir(), Info(), "calibration: test\n", Patient());
    SubmitPaced(&recorder, 0, 30);
    StereoFrame lost_right = Pair(30);
    lost_right.right = cv::Mat();
    EXPECT_FALSE(recorder.Submit(lost_right));
    recorder.Stop();
    const RecorderStatus status = recorder.status();
    EXPECT_FALSE(status.recording);
    EXPECT_EQ(status.frames_written, 30);
    EXPECT_EQ(status.frames_dropped, 0);
    EXPECT_EQ(status.single_frames, 1);
    EXPECT_TRUE(status.stopped_because.empty()) << status.stopped_because;
    EXPECT_NEAR(status.elapsed_s, 2.9, 1e-9);
    EXPECT_GT(status.free_bytes, 0u);
    EXPECT_FALSE(recorder.Submit(Pair(31)));
  }
  RecordingReader reader(dir());
  ASSERT_EQ(reader.frame_count(), 30);
  EXPECT_TRUE(reader.warnings().empty());
  const StereoFrame frame = reader.Read(17);
  EXPECT_NEAR(frame.left_time_s, 1.7, 1e-6);
  EXPECT_NEAR(frame.right_time_s, 1.704, 1e-6);
  EXPECT_EQ(frame.left.at<cv::Vec3b>(5, 5)[0], 17);
  EXPECT_EQ(frame.right.at<cv::Vec3b>(5, 5)[0], 24);
}

// The disk fills up during the recording: it stops by itself with a message naming the
// directory, and what was written before stays readable.
TEST_F(LiveRecorderTest, StopsCleanlyWhenTheDiskFillsUp) {
  std::atomic<uint64_t> free_bytes{uint64_t{1} << 30};
  RecorderOptions options = Patient();
  options.min_free_mb = 100.0;
  options.free_bytes = [&](const std::string&) { return free_bytes.load(); };
  LiveRecorder recorder(dir(), Info(), "calibration: test\n", options);
  SubmitPaced(&recorder, 0, 25);
  WaitForWriter(recorder);
  free_bytes = uint64_t{50} << 20;
  SubmitPaced(&recorder, 25, 20);
  WaitForWriter(recorder);
  const RecorderStatus status = recorder.status();
  EXPECT_FALSE(status.recording);
  EXPECT_NE(status.stopped_because.find("nearly full"), std::string::npos)
      << status.stopped_because;
  EXPECT_NE(status.stopped_because.find(dir()), std::string::npos) << status.stopped_because;
  EXPECT_NE(status.stopped_because.find("50 MB free"), std::string::npos) << status.stopped_because;
  // Space is checked once a recorded second: frames 20..29 may still have gone in.
  EXPECT_GE(status.frames_written, 25);
  EXPECT_LE(status.frames_written, 31);
  RecordingReader reader(dir());
  EXPECT_EQ(reader.frame_count(), status.frames_written);
  EXPECT_EQ(reader.Read(reader.frame_count() - 1).left.at<cv::Vec3b>(0, 0)[0],
            reader.frame_count() - 1);
}

// Issue 25, fault injection: the disk fills for real mid-recording. In a child process
// RLIMIT_FSIZE makes every write past 96 kB fail (EFBIG, as ENOSPC would); the free-space check
// sees plenty, so only the failing writes can stop it. The recording must stop, say why naming
// the folder, and keep every pair written before.
TEST_F(LiveRecorderTest, WritesThatFailStopTheRecordingAndKeepWhatWasWritten) {
  int report[2];
  ASSERT_EQ(::pipe(report), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(report[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{96 << 10, 96 << 10};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    RecorderOptions options = Patient();
    options.free_bytes = [](const std::string&) { return uint64_t{1} << 40; };
    RecorderStatus status;
    {
      LiveRecorder recorder(dir(), Info(), "calibration: test\n", options);
      cv::RNG random(25);
      for (int k = 0; k < 100 && recorder.status().recording; ++k) {
        StereoFrame pair = Pair(k);
        random.fill(pair.left, cv::RNG::UNIFORM, 0, 256);  // noise: no codec makes it small
        random.fill(pair.right, cv::RNG::UNIFORM, 0, 256);
        recorder.Submit(pair);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      WaitForWriter(recorder);
      status = recorder.status();
    }  // the writer thread joined before the child exits
    const std::string text = std::to_string(status.frames_written) + "\n" + status.stopped_because;
    if (::write(report[1], text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
      ::_exit(3);
    }
    ::_exit(status.recording ? 2 : 0);
  }
  ::close(report[1]);
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = ::read(report[0], buffer, sizeof(buffer))) > 0;) text.append(buffer, n);
  ::close(report[0]);
  int exit_status = 0;
  ASSERT_EQ(::waitpid(pid, &exit_status, 0), pid);
  ASSERT_TRUE(WIFEXITED(exit_status)) << text;
  EXPECT_EQ(WEXITSTATUS(exit_status), 0) << "still recording after 100 pairs: " << text;
  const size_t line_end = text.find('\n');
  ASSERT_NE(line_end, std::string::npos) << text;
  const int64_t written = std::stoll(text.substr(0, line_end));
  const std::string why = text.substr(line_end + 1);
  std::printf("stopped after %lld pairs: %s\n", static_cast<long long>(written), why.c_str());
  EXPECT_GE(written, 1);
  EXPECT_NE(why.find(dir()), std::string::npos) << why;
  RecordingReader reader(dir());
  EXPECT_GE(reader.frame_count(), written);
  for (int64_t i = 0; i < written; ++i) EXPECT_FALSE(reader.Read(i).left.empty()) << i;
}

// A writer that cannot keep up never holds up the caller: beyond the backlog, pairs are
// dropped and counted.
TEST_F(LiveRecorderTest, ABurstBeyondTheBacklogIsDroppedNotWaitedFor) {
  RecorderOptions options;
  options.max_backlog_s = 0.5;  // 5 pairs at 10 fps
  LiveRecorder recorder(dir(), Info(), "calibration: test\n", options);
  const auto start = std::chrono::steady_clock::now();
  int taken = 0;
  for (int k = 0; k < 200; ++k) taken += recorder.Submit(Pair(k)) ? 1 : 0;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  recorder.Stop();
  const RecorderStatus status = recorder.status();
  EXPECT_EQ(status.frames_written, taken);
  EXPECT_EQ(status.frames_dropped, 200 - taken);
  EXPECT_GT(status.frames_dropped, 0);
}

// A live recording carries the rig file as it is and the hull-point templates it names, so
// the recording processes with hull points as the cameras did.
TEST_F(LiveRecorderTest, StartLiveRecordingCarriesTheRigAndItsHullTemplates) {
  const fs::path rig_dir = dir_.string() + "_rig";
  fs::create_directories(rig_dir / "templates");
  StereoRig rig = MakeStandardRig(8.14, 20.0, Intrinsics::FromHfov(64, 48, 43.0));
  HullPoint point;
  point.name = "bow";
  point.left.seen = true;
  point.left.template_file = "templates/bow_left.png";
  rig.hull_points.push_back(point);
  SaveRig(rig, (rig_dir / "rig.yaml").string());
  std::ofstream(rig_dir / "templates" / "bow_left.png") << "png bytes";

  LiveRecordingSpec spec;
  spec.dir = dir();
  spec.rig_path = (rig_dir / "rig.yaml").string();
  std::unique_ptr<LiveRecorder> recorder =
      StartLiveRecording(spec, "rtsp://a/left", "rtsp://a/right", cv::Size(64, 48), 12.5);
  SubmitPaced(recorder.get(), 0, 3);
  recorder->Stop();
  RecordingReader reader(dir());
  EXPECT_EQ(reader.info().source, "live:rtsp://a/left | rtsp://a/right");
  EXPECT_EQ(reader.info().video_codec, "h264");
  EXPECT_EQ(reader.info().fps, 12.5);
  EXPECT_EQ(reader.frame_count(), 3);
  EXPECT_EQ(LoadRig(reader.CalibrationPath()).hull_points.size(), 1u);
  std::ifstream copied(dir_ / "templates" / "bow_left.png");
  std::string contents;
  std::getline(copied, contents);
  EXPECT_EQ(contents, "png bytes");
  fs::remove_all(rig_dir);
}

TEST_F(LiveRecorderTest, ADirectoryThatCannotBeCreatedIsNamed) {
  try {
    LiveRecorder recorder("/proc/lookout/cannot", Info(), "calibration: test\n");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/lookout/cannot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lookout
