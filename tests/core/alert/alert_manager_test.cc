// The MSC.302(87) state machine on a fake clock: raise, silence and re-sound after 30 s,
// acknowledge here and from a central display, rectify, cautions.
#include "core/alert/alert_manager.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

AlertCondition Cpa(int target, AlertCategory category = AlertCategory::kA) {
  return {{static_cast<int>(AlertKind::kCpaTcpa), target}, AlertPriority::kAlarm, category, "CPA"};
}

AlertState StateOf(const AlertManager& m, int target) {
  for (const Alert& a : m.Current()) {
    if (a.key.instance == target) return a.state;
  }
  return AlertState::kNormal;
}

TEST(AlertManager, RaisedAlarmSoundsUntilAcknowledgedThenNormalWhenRectified) {
  AlertManager m;
  m.Update(0.0, {Cpa(3)});
  EXPECT_EQ(StateOf(m, 3), AlertState::kActiveUnacknowledged);
  EXPECT_EQ(m.Sounding(), AlertPriority::kAlarm);
  m.Update(1.0, {Cpa(3)});  // still true: no new change
  EXPECT_TRUE(m.Acknowledge({static_cast<int>(AlertKind::kCpaTcpa), 3}, 1.5));
  EXPECT_EQ(StateOf(m, 3), AlertState::kActiveAcknowledged);
  EXPECT_FALSE(m.Sounding().has_value());
  m.Update(2.0, {});
  EXPECT_TRUE(m.Current().empty());
  const std::vector<AlertChange> changes = m.TakeChanges();
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0].cause, "raised");
  EXPECT_EQ(changes[1].cause, "acknowledged");
  EXPECT_EQ(changes[2].cause, "normal");
  EXPECT_EQ(changes[2].alert.revision, 3);
  EXPECT_TRUE(m.TakeChanges().empty());
}

TEST(AlertManager, SilencedAlarmSoundsAgainAfter30Seconds) {
  AlertManager m;
  m.Update(10.0, {Cpa(1)});
  EXPECT_TRUE(m.Silence({static_cast<int>(AlertKind::kCpaTcpa), 1}, 12.0));
  for (double t = 12.1; t < 41.95; t += 0.1) {
    m.Update(t, {Cpa(1)});
    ASSERT_EQ(StateOf(m, 1), AlertState::kActiveSilenced) << "at " << t << " s";
    ASSERT_FALSE(m.Sounding().has_value());
  }
  m.Update(42.0, {Cpa(1)});
  EXPECT_EQ(StateOf(m, 1), AlertState::kActiveUnacknowledged);
  EXPECT_EQ(m.Sounding(), AlertPriority::kAlarm);
  EXPECT_EQ(m.TakeChanges().back().cause, "re-sounded");
}

TEST(AlertManager, UnacknowledgedAlarmThatClearsStaysRectifiedUntilAcknowledged) {
  AlertManager m;
  m.Update(0.0, {Cpa(5)});
  m.Update(5.0, {});
  EXPECT_EQ(StateOf(m, 5), AlertState::kRectifiedUnacknowledged);
  EXPECT_FALSE(m.Sounding().has_value());  // rectified: shown, not sounded
  m.Update(6.0, {Cpa(5)});                 // back again before anyone looked: sounds
  EXPECT_EQ(StateOf(m, 5), AlertState::kActiveUnacknowledged);
  m.Update(7.0, {});
  EXPECT_TRUE(m.Acknowledge({static_cast<int>(AlertKind::kCpaTcpa), 5}, 8.0));
  EXPECT_TRUE(m.Current().empty());
}

TEST(AlertManager, CentralDisplayAcknowledgesCategoryBOnly) {
  AlertManager m;
  m.Update(0.0, {Cpa(1, AlertCategory::kA), Cpa(2, AlertCategory::kB)});
  const int id = static_cast<int>(AlertKind::kCpaTcpa);
  EXPECT_FALSE(m.Acknowledge({id, 1}, 1.0, AlertSource::kCentralDisplay));
  EXPECT_TRUE(m.Acknowledge({id, 2}, 1.0, AlertSource::kCentralDisplay));
  EXPECT_EQ(StateOf(m, 1), AlertState::kActiveUnacknowledged);
  EXPECT_EQ(StateOf(m, 2), AlertState::kActiveAcknowledged);
  EXPECT_TRUE(m.Silence({id, 1}, 1.0));  // silencing from anywhere is allowed
  EXPECT_EQ(m.AcknowledgeAll(2.0), 1);
  EXPECT_EQ(StateOf(m, 1), AlertState::kActiveAcknowledged);
}

TEST(AlertManager, CautionIsShownNeverSoundedNorAcknowledged) {
  AlertManager m;
  const AlertCondition caution{{static_cast<int>(AlertKind::kTrackCapacity), 0},
                               AlertPriority::kCaution,
                               AlertCategory::kB,
                               "numbers"};
  m.Update(0.0, {caution});
  ASSERT_EQ(m.Current().size(), 1u);
  EXPECT_EQ(m.Current()[0].state, AlertState::kActiveAcknowledged);
  EXPECT_FALSE(m.Sounding().has_value());
  m.Update(1.0, {});
  EXPECT_TRUE(m.Current().empty());
}

TEST(AlertManager, CurrentListsAlarmsFirstThenNewestFirst) {
  AlertManager m;
  const AlertCondition lost{{static_cast<int>(AlertKind::kLostTarget), 9},
                            AlertPriority::kWarning,
                            AlertCategory::kB,
                            "lost"};
  m.Update(0.0, {lost});
  m.Update(1.0, {lost, Cpa(1)});
  m.Update(2.0, {lost, Cpa(1), Cpa(2)});
  const std::vector<Alert> list = m.Current();
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].key.instance, 2);
  EXPECT_EQ(list[1].key.instance, 1);
  EXPECT_EQ(list[2].priority, AlertPriority::kWarning);
}

TEST(AlertManager, SameInputsGiveTheSameChanges) {
  const auto run = [] {
    AlertManager m;
    std::vector<std::string> log;
    for (int f = 0; f < 600; ++f) {
      const double t = f * 0.1;
      std::vector<AlertCondition> active;
      if (f % 170 < 120) active.push_back(Cpa(1));
      if (f == 50) m.Silence({static_cast<int>(AlertKind::kCpaTcpa), 1}, t);
      m.Update(t, active);
      for (const AlertChange& c : m.TakeChanges()) {
        log.push_back(std::to_string(c.time_s) + c.cause + AlertStateName(c.alert.state));
      }
    }
    return log;
  };
  const std::vector<std::string> first = run();
  EXPECT_GT(first.size(), 5u);
  EXPECT_EQ(first, run());
}

}  // namespace
}  // namespace lookout
