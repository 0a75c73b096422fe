// alerts.csv written and read back; a malformed line named.
#include "core/alert/alert_log.h"

#include "core/util/check.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

TEST(AlertLog, RoundTripsEveryField) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("alerts_" + std::to_string(getpid()) + ".csv"))
          .string();
  AlertChange c;
  c.time_s = 12.5;
  c.alert.key = {10001, 3};
  c.alert.priority = AlertPriority::kAlarm;
  c.alert.category = AlertCategory::kA;
  c.alert.state = AlertState::kRectifiedUnacknowledged;
  c.alert.text = "Target 3 CPA 0.10 NM, \"close\"";
  c.cause = "rectified";
  {
    std::ofstream out(path);
    WriteAlertLogHeader(out);
    WriteAlertLogRow(out, c);
  }
  const std::vector<AlertChange> read = ReadAlertLog(path);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_DOUBLE_EQ(read[0].time_s, 12.5);
  EXPECT_EQ(read[0].alert.key, c.alert.key);
  EXPECT_EQ(read[0].alert.priority, AlertPriority::kAlarm);
  EXPECT_EQ(read[0].alert.category, AlertCategory::kA);
  EXPECT_EQ(read[0].alert.state, AlertState::kRectifiedUnacknowledged);
  EXPECT_EQ(read[0].cause, "rectified");
  EXPECT_EQ(read[0].alert.text, c.alert.text);

  std::ofstream(path, std::ios::app) << "13.0,10001,3,alarm,A,sounding,raised,\"x\"\n";
  try {
    ReadAlertLog(path);
    FAIL() << "a bad state was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":3: state"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// A live log: appended to across openings, the header written once.
TEST(AlertLogFile, AppendsAcrossOpeningsWithOneHeader) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("alerts_live_" + std::to_string(getpid()) + ".csv"))
                               .string();
  std::filesystem::remove(path);
  AlertChange c;
  c.time_s = 1.0;
  c.alert.key = {10011, 1};
  c.alert.priority = AlertPriority::kAlarm;
  c.alert.state = AlertState::kActiveUnacknowledged;
  c.alert.text = "The left camera delivers no images";
  c.cause = "raised";
  {
    AlertLogFile log(path);
    log.Append({c});
  }
  c.time_s = 2.0;
  c.alert.state = AlertState::kActiveAcknowledged;
  c.cause = "acknowledged";
  {
    AlertLogFile log(path);
    EXPECT_EQ(log.path(), path);
    log.Append({c});
  }
  const std::vector<AlertChange> read = ReadAlertLog(path);  // one header, or it throws
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].cause, "raised");
  EXPECT_EQ(read[1].alert.state, AlertState::kActiveAcknowledged);
  std::filesystem::remove(path);

  const std::string missing = (std::filesystem::temp_directory_path() /
                               ("no_such_dir_" + std::to_string(getpid())) / "alerts.csv")
                                  .string();
  try {
    AlertLogFile bad(missing);
    FAIL() << "a log in a missing folder was opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lookout
