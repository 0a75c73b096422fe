// The sensor alerts of the alert stage: a camera without images, the sea-sky line unfound,
// target numbers nearly used up; and commands by ACN.
#include "core/alert/bridge_alerts.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

bool Has(const std::vector<Alert>& alerts, AlertKind kind, int instance) {
  for (const Alert& a : alerts) {
    if (a.key.identifier == static_cast<int>(kind) && a.key.instance == instance) return true;
  }
  return false;
}

TEST(BridgeAlerts, CameraLostAfterItsDelayAndRectifiedWhenBack) {
  BridgeAlerts alerts;
  AlertOptions o;  // 1 s
  SensorStatus right_gone;
  right_gone.right_camera = false;
  EXPECT_TRUE(alerts.Update(0.0, {}, {}, o).empty());
  EXPECT_FALSE(Has(alerts.Update(0.1, {}, right_gone, o), AlertKind::kCameraLost, 2));
  EXPECT_FALSE(Has(alerts.Update(1.0, {}, right_gone, o), AlertKind::kCameraLost, 2));
  const std::vector<Alert> lost = alerts.Update(1.1, {}, right_gone, o);
  ASSERT_TRUE(Has(lost, AlertKind::kCameraLost, 2));
  EXPECT_EQ(alerts.Sounding(), AlertPriority::kAlarm);
  // No horizon warning for the missing camera: the camera alarm says why.
  for (double t = 1.2; t < 20.0; t += 0.5) {
    SensorStatus s = right_gone;
    s.attitude_measured = false;
    EXPECT_FALSE(Has(alerts.Update(t, {}, s, o), AlertKind::kHorizonLost, 0));
  }
  const std::vector<Alert> back = alerts.Update(20.0, {}, {}, o);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].state, AlertState::kRectifiedUnacknowledged);
}

TEST(BridgeAlerts, HorizonWarningAfterTenSecondsUnmeasured) {
  BridgeAlerts alerts;
  AlertOptions o;
  SensorStatus held;
  held.attitude_measured = false;
  for (double t = 0.0; t < 9.95; t += 0.1) {
    ASSERT_FALSE(Has(alerts.Update(t, {}, held, o), AlertKind::kHorizonLost, 0)) << t;
  }
  EXPECT_TRUE(Has(alerts.Update(10.0, {}, held, o), AlertKind::kHorizonLost, 0));
  o.horizon_alert = false;  // switched off while unacknowledged: rectified, not forgotten
  const std::vector<Alert> off = alerts.Update(10.1, {}, held, o);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].state, AlertState::kRectifiedUnacknowledged);
}

TEST(BridgeAlerts, CapacityCaution) {
  BridgeAlerts alerts;
  AlertOptions o;
  o.capacity_caution_at = 3;
  std::vector<Target> targets(3);
  for (int i = 0; i < 3; ++i) {
    targets[i].id = i + 1;
    targets[i].range_m = 1e6;  // beyond max_range_m: no target alerts
  }
  const std::vector<Alert> list = alerts.Update(0.0, targets, {}, o);
  ASSERT_TRUE(Has(list, AlertKind::kTrackCapacity, 0));
  EXPECT_EQ(list[0].priority, AlertPriority::kCaution);
  EXPECT_FALSE(alerts.Sounding().has_value());
}

TEST(BridgeAlerts, CommandsApplyAtTheLastFrameTime) {
  BridgeAlerts alerts;
  AlertOptions o;
  SensorStatus gone;
  gone.left_camera = false;
  alerts.Update(0.0, {}, gone, o);
  alerts.Update(2.0, {}, gone, o);
  AlertCommand silence;
  silence.kind = AlertCommand::Kind::kSilence;
  silence.key = {static_cast<int>(AlertKind::kCameraLost), 1};
  EXPECT_TRUE(alerts.Apply(silence));
  EXPECT_EQ(alerts.Update(31.9, {}, gone, o)[0].state, AlertState::kActiveSilenced);
  EXPECT_EQ(alerts.Update(32.0, {}, gone, o)[0].state, AlertState::kActiveUnacknowledged);
  AlertCommand ack;
  ack.key = silence.key;
  ack.from = AlertSource::kCentralDisplay;  // category B: may be acknowledged remotely
  EXPECT_TRUE(alerts.Apply(ack));
  std::vector<AlertChange> changes = alerts.TakeChanges();
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().cause, "acknowledged");
  EXPECT_DOUBLE_EQ(changes.back().time_s, 32.0);
}

// What the display shows after a command, before the next frame (playback paused).
TEST(BridgeAlerts, SnapshotShowsACommandAtOnce) {
  BridgeAlerts alerts;
  AlertOptions o;
  SensorStatus gone;
  gone.left_camera = false;
  alerts.Update(0.0, {}, gone, o);
  alerts.Update(2.0, {}, gone, o);
  const AlertKey key{static_cast<int>(AlertKind::kCameraLost), 1};
  AlertSnapshot before = alerts.Snapshot();
  EXPECT_DOUBLE_EQ(before.time_s, 2.0);
  ASSERT_EQ(before.alerts.size(), 1u);
  EXPECT_EQ(before.alerts[0].state, AlertState::kActiveUnacknowledged);
  EXPECT_EQ(before.sounding, AlertPriority::kAlarm);
  AlertCommand ack;
  ack.key = key;
  ASSERT_TRUE(alerts.Apply(ack));
  const AlertSnapshot after = alerts.Snapshot();
  ASSERT_EQ(after.alerts.size(), 1u);
  EXPECT_EQ(after.alerts[0].state, AlertState::kActiveAcknowledged);
  EXPECT_FALSE(after.sounding.has_value());
  EXPECT_DOUBLE_EQ(after.time_s, 2.0);
  // The change is still reported with the next frame, for the log and ALF.
  const std::vector<AlertChange> changes = alerts.TakeChanges();
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().cause, "acknowledged");

  AlertCommand suppress;
  suppress.kind = AlertCommand::Kind::kSuppressTarget;
  suppress.target_id = 7;
  ASSERT_TRUE(alerts.Apply(suppress));
  EXPECT_EQ(alerts.Snapshot().suppressed, std::vector<int>{7});
  suppress.kind = AlertCommand::Kind::kUnsuppressTarget;
  ASSERT_TRUE(alerts.Apply(suppress));
  EXPECT_TRUE(alerts.Snapshot().suppressed.empty());
}

}  // namespace
}  // namespace lookout
