// EvaluateAlarms on constructed truth, tracks and alert logs: each alarm's delay, a missed one
// and a false one are built in and must come out as built.
#include "core/eval/alarm_evaluation.h"

#include "core/alert/alert.h"

#include <cmath>

#include "constructed_truth.h"
#include <gtest/gtest.h>

namespace lookout {
namespace {

using namespace testing_truth;  // NOLINT: the constructed truth's helpers

AlertChange CpaAlarm(double time_s, int target_id) {
  AlertChange c;
  c.time_s = time_s;
  c.cause = "raised";
  c.alert.key = {static_cast<int>(AlertKind::kCpaTcpa), target_id};
  c.alert.priority = AlertPriority::kAlarm;
  c.alert.text = "Target " + std::to_string(target_id) + " CPA";
  return c;
}

// Own ship still; a boat 1500 m ahead coming straight at us at 10 kn (CPA 0, TCPA 292 s: inside
// the default 463 m / 360 s from the start) and a ship 1500 m out on the beam steaming away.
std::vector<TruthFrame> Encounters() {
  return Truth({{"boat", 0, 1500, 180, 10}, {"ship", 1500, 0, 90, 10}}, 30, 0);
}

TEST(EvaluateAlarms, DelayCountsFromTheLaterOfConditionAndConfirmation) {
  const auto truth = Encounters();
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 300, &rows, [](TrackRow* r) {
    if (r->time_s < 4.0) r->state = "acquiring";  // confirmed at 4 s
  });
  AddTrack(truth, 1, 5, 0, 300, &rows);
  const AlarmEvaluation a =
      EvaluateAlarms(truth, rows, AssociateTracks(truth, rows, {}), {CpaAlarm(6.5, 3)}, {});
  ASSERT_EQ(a.targets.size(), 2u);
  EXPECT_TRUE(a.targets[0].condition);
  EXPECT_DOUBLE_EQ(a.targets[0].condition_s, 0.0);
  EXPECT_DOUBLE_EQ(a.targets[0].confirmed_s, 4.0);
  EXPECT_NEAR(a.targets[0].delay_s, 2.5, 1e-9);
  EXPECT_FALSE(a.targets[1].condition);
  EXPECT_EQ(a.alarms, 1);
  EXPECT_EQ(a.false_alarms, 0);
  EXPECT_EQ(a.missed, 0);
  EXPECT_NEAR(a.median_delay_s, 2.5, 1e-9);
}

TEST(EvaluateAlarms, NoAlarmOnATargetInsideTheLimitsIsMissedAndOneOnAnOpeningShipIsFalse) {
  const auto truth = Encounters();
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 300, &rows);
  AddTrack(truth, 1, 5, 0, 300, &rows);
  const AlarmEvaluation a =
      EvaluateAlarms(truth, rows, AssociateTracks(truth, rows, {}), {CpaAlarm(10.0, 5)}, {});
  EXPECT_TRUE(a.targets[0].missed);
  EXPECT_EQ(a.missed, 1);
  EXPECT_EQ(a.false_alarms, 1);
  ASSERT_EQ(a.false_alarm_texts.size(), 1u);
  EXPECT_NE(a.false_alarm_texts[0].find("ship"), std::string::npos);
  EXPECT_NEAR(a.false_per_hour, 1.0 / (29.9 / 3600.0), 1e-6);
  EXPECT_TRUE(std::isnan(a.median_delay_s));
}

TEST(EvaluateAlarms, AnAlarmOnNoTrackedTargetIsFalse) {
  const auto truth = Encounters();
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 300, &rows);
  const AlarmEvaluation a = EvaluateAlarms(truth, rows, AssociateTracks(truth, rows, {}),
                                           {CpaAlarm(1.0, 3), CpaAlarm(2.0, 42)}, {});
  EXPECT_EQ(a.alarms, 2);
  EXPECT_EQ(a.false_alarms, 1);
  EXPECT_NEAR(a.targets[0].delay_s, 1.0, 1e-9);
}

TEST(EvaluateAlarms, AnAisStationsAlarmBelongsToTheShipSendingItsMmsi) {
  auto truth = Encounters();
  for (TruthFrame& f : truth) {
    f.targets[0].mmsi = 211876540;  // the boat
    f.targets[1].mmsi = 636012345;  // the ship
  }
  std::vector<TrackRow> rows;
  AddTrack(truth, 0, 3, 0, 300, &rows);
  AlertChange boat = CpaAlarm(2.0, AisAlertInstance(211876540));
  boat.alert.key.identifier = static_cast<int>(AlertKind::kAisCpaTcpa);
  AlertChange ship = CpaAlarm(3.0, AisAlertInstance(636012345));
  ship.alert.key.identifier = static_cast<int>(AlertKind::kAisCpaTcpa);
  const AlarmEvaluation a =
      EvaluateAlarms(truth, rows, AssociateTracks(truth, rows, {}), {boat, ship}, {});
  EXPECT_EQ(a.alarms, 2);
  EXPECT_NEAR(a.targets[0].delay_s, 2.0, 1e-9);
  EXPECT_EQ(a.false_alarms, 1);  // the ship opening on the beam was never near
  ASSERT_EQ(a.false_alarm_texts.size(), 1u);
  EXPECT_NE(a.false_alarm_texts[0].find("ship"), std::string::npos);
}

}  // namespace
}  // namespace lookout
