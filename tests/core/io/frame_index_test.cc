#include "core/io/frame_index.h"

#include "core/util/check.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Writes `contents` to a fresh file under the temp dir and returns its path.
class FrameIndexTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    path_ = (fs::temp_directory_path() / ("lookout_frame_index_test_" + std::to_string(::getpid()) +
                                          "_" + std::to_string(counter++) + ".csv"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  const std::string& Write(const std::string& contents) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << contents;
    return path_;
  }
  std::string path_;
};

TEST(FormatFrameIndexLine, KeepsMicroseconds) {
  EXPECT_EQ(FormatFrameIndexLine(0, {0.0, 0.0}), "0,0.000000,0.000000\n");
  EXPECT_EQ(FormatFrameIndexLine(12345, {3600.1234567, 3600.5}), "12345,3600.123457,3600.500000\n");
}

TEST_F(FrameIndexTest, ReadsWhatIsFormatted) {
  const FrameIndexFile index = ReadFrameIndex(Write(std::string(kFrameIndexHeader) + "\n" +
                                                    FormatFrameIndexLine(0, {0.5, 0.25}) +
                                                    FormatFrameIndexLine(1, {0.6, 0.35})));
  EXPECT_TRUE(index.exists);
  EXPECT_TRUE(index.complete);
  EXPECT_TRUE(index.problem.empty());
  ASSERT_EQ(index.rows.size(), 2u);
  EXPECT_EQ(index.rows[1].left_time_s, 0.6);
  EXPECT_EQ(index.rows[1].right_time_s, 0.35);
}

TEST_F(FrameIndexTest, MissingAndEmptyFilesDoNotExist) {
  EXPECT_FALSE(ReadFrameIndex(path_).exists);
  EXPECT_FALSE(ReadFrameIndex(Write("")).exists);
}

TEST_F(FrameIndexTest, HeaderOnlyIsCompleteWithNoRows) {
  const FrameIndexFile index = ReadFrameIndex(Write(std::string(kFrameIndexHeader) + "\n"));
  EXPECT_TRUE(index.complete);
  EXPECT_TRUE(index.rows.empty());
}

TEST_F(FrameIndexTest, CutHeaderIsIncomplete) {
  const FrameIndexFile index = ReadFrameIndex(Write("index,left_ti"));
  EXPECT_TRUE(index.exists);
  EXPECT_FALSE(index.complete);
  EXPECT_TRUE(index.rows.empty());
}

TEST_F(FrameIndexTest, CutLastLineIsDropped) {
  const FrameIndexFile index =
      ReadFrameIndex(Write(std::string(kFrameIndexHeader) + "\n0,0.1,0.1\n1,0.2,0.2\n2,0.3,0."));
  EXPECT_FALSE(index.complete);
  EXPECT_EQ(index.rows.size(), 2u);
  EXPECT_THAT(index.problem, HasSubstr("cut"));
}

TEST_F(FrameIndexTest, BadRowEndsTheValidPart) {
  for (const char* bad :
       {"2,0.3\n", "3,0.3,0.3\n", "2,x,0.3\n", "2,0.3,0.3,9\n", "\n", "2,nan,0.3\n"}) {
    const FrameIndexFile index = ReadFrameIndex(
        Write(std::string(kFrameIndexHeader) + "\n0,0.1,0.1\n1,0.2,0.2\n" + bad + "3,0.4,0.4\n"));
    EXPECT_FALSE(index.complete) << bad;
    EXPECT_EQ(index.rows.size(), 2u) << bad;
    EXPECT_THAT(index.problem, HasSubstr("line 4")) << bad;
  }
}

TEST_F(FrameIndexTest, CrLfLinesAreAccepted) {
  const FrameIndexFile index =
      ReadFrameIndex(Write(std::string(kFrameIndexHeader) + "\r\n0,0.1,0.2\r\n"));
  EXPECT_TRUE(index.complete);
  ASSERT_EQ(index.rows.size(), 1u);
  EXPECT_EQ(index.rows[0].right_time_s, 0.2);
}

TEST_F(FrameIndexTest, ForeignHeaderThrowsNamingTheFile) {
  try {
    ReadFrameIndex(Write("time,x,y\n0,1,2\n"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path_));
    EXPECT_THAT(e.what(), HasSubstr("time,x,y"));
  }
}

TEST(CompleteFrameTimes, WithoutRowsUsesIndexOverFps) {
  const std::vector<FrameTimes> times = CompleteFrameTimes({}, 3, 4.0);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0].left_time_s, 0.0);
  EXPECT_EQ(times[2].left_time_s, 0.5);
  EXPECT_EQ(times[2].right_time_s, 0.5);
}

TEST(CompleteFrameTimes, ContinuesFromTheLastKnownTime) {
  const std::vector<FrameTimes> times = CompleteFrameTimes({{10.0, 10.5}, {11.0, 11.5}}, 4, 2.0);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[1].left_time_s, 11.0);
  EXPECT_EQ(times[2].left_time_s, 11.5);
  EXPECT_EQ(times[3].right_time_s, 12.5);
}

TEST(CompleteFrameTimes, CutsExtraRows) {
  EXPECT_EQ(CompleteFrameTimes({{1.0, 1.0}, {2.0, 2.0}}, 1, 10.0).size(), 1u);
  EXPECT_THROW(CompleteFrameTimes({}, 1, 0.0), Error);
}

}  // namespace
}  // namespace lookout
