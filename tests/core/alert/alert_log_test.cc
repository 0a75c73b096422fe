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

}  // namespace
}  // namespace lookout
