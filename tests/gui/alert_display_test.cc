// Alerts on the watch officer's display (issue 19), in a real window on the bundled demo (its
// first 110 frames): the fishing boat, heading for own ship (true CPA about 70 m), raises its
// CPA/TCPA alarm with the boat's target number as the instance, found from the truth by
// position; it flashes in the table, the video and the plan until acknowledged; Acknowledge
// while playback is paused shows active-acknowledged at once and stops the flashing; the ferry
// and the container ship, whose true CPA is far beyond the limit, raise none; a target's
// alerts are suppressed from the table; without an audio device the status bar says sound is
// off. Screenshots in the day and night palettes go to $LOOKOUT_TEST_OUTPUT.

#include "core/io/truth_file.h"
#include "gui/alert_list.h"
#include "gui/alert_list_model.h"
#include "gui/alert_sound.h"
#include "gui/main_window.h"
#include "gui/plan_view.h"
#include "gui/target_table.h"
#include "gui/target_table_model.h"
#include "gui/video_view.h"

#include <cmath>

#include "gui_test_support.h"
#include <QElapsedTimer>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>

namespace lookout::gui {
namespace {

constexpr int kDemoFrames = 110;
constexpr int kLongMs = 240 * 1000;  // processing 100 frames on a shared, loaded machine
constexpr int kShortMs = 30 * 1000;
constexpr int kCpaTcpa = static_cast<int>(AlertKind::kCpaTcpa);

// The target nearest the ship's position, within 5 % of its range plus half its length (as
// main_window_test.cc: the tracker measures the edges it sees, the truth is amidships).
const Target* Nearest(const std::vector<Target>& targets, const TruthTarget& ship) {
  const Eigen::Vector2d truth_xz(ship.position_m.x(), ship.position_m.z());
  const double gate_m = 0.05 * ship.range_m + ship.length_m / 2.0;
  const Target* best = nullptr;
  for (const Target& t : targets) {
    const double d = (t.xz_m - truth_xz).norm();
    if (d <= gate_m && (!best || d < (best->xz_m - truth_xz).norm())) best = &t;
  }
  return best;
}

const TruthTarget* Named(const TruthFrame& frame, const std::string& name) {
  for (const TruthTarget& t : frame.targets) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace

class AlertDisplayTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void FishingBoatRaisesItsCpaAlarmAndFlashes();
  void NoCpaAlarmForTheFerryOrTheContainerShip();
  void TankerOutsideTheViewAlarmsByItsAis();
  void AcknowledgeWhilePausedStopsTheFlashing();
  void SuppressedTargetIsMarkedAndRaisesNothing();
  void SoundIsOffWithoutAnAudioDevice();
  void cleanupTestCase() { window_.reset(); }

 private:
  const Alert* CpaAlarmOf(int id) const {
    return window_->alert_list()->model()->Find({kCpaTcpa, id});
  }
  // Waits for the lit phase of the flash (the alert colours on), then saves the window.
  void SaveLitShot(const QString& name);
  int TargetOf(const std::string& name, int frame) const;

  std::unique_ptr<MainWindow> window_;
  QString demo_;
  std::vector<TruthFrame> truth_;
  int boat_id_ = 0;
};

void AlertDisplayTest::initTestCase() {
  QSettings().clear();
  demo_ = testing::DemoRecording(kDemoFrames);
  truth_ = ReadTruthFrames(QDir(demo_).filePath(QStringLiteral("truth.jsonl")).toStdString());
  QCOMPARE(static_cast<int>(truth_.size()), kDemoFrames);
  window_ = std::make_unique<MainWindow>();
  window_->SetErrorDialogsEnabled(false);
  window_->SetFastPlayback(true);  // every frame processed: the alerts of `lookout process`
  window_->resize(1600, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

int AlertDisplayTest::TargetOf(const std::string& name, int frame) const {
  const TruthTarget* ship = Named(truth_[static_cast<size_t>(frame)], name);
  if (!ship) return 0;
  const Target* target = Nearest(window_->target_table()->target_model()->targets(), *ship);
  return target ? target->id : 0;
}

void AlertDisplayTest::SaveLitShot(const QString& name) {
  QTRY_VERIFY_WITH_TIMEOUT(window_->alert_marks().flash_on, kShortMs);
  window_->PresentNow();
  QVERIFY(window_->grab().save(QDir(testing::OutputDir()).filePath(name)));
}

void AlertDisplayTest::FishingBoatRaisesItsCpaAlarmAndFlashes() {
  QSignalSpy opened(window_.get(), &MainWindow::RecordingOpened);
  window_->OpenRecording(demo_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  window_->PauseAfter(99);
  window_->Play();
  QTRY_VERIFY_WITH_TIMEOUT(
      window_->shown_frame() && window_->shown_frame()->index == 99 && !window_->playing(),
      kLongMs);
  window_->PresentNow();

  boat_id_ = TargetOf("fishing boat", 99);
  QVERIFY2(boat_id_ > 0, "the fishing boat is not in the table");
  const Alert* alarm = CpaAlarmOf(boat_id_);
  QStringList listed;
  for (const Alert& a : window_->alert_list()->model()->alerts()) {
    listed << QStringLiteral("%1/%2 %3 %4")
                  .arg(a.key.identifier)
                  .arg(a.key.instance)
                  .arg(AlertStateName(a.state), QString::fromStdString(a.text));
  }
  qInfo("alerts at frame 100: %s", qPrintable(listed.join(QStringLiteral("; "))));
  QVERIFY2(alarm,
           qPrintable(
               QStringLiteral("no CPA/TCPA alarm for the fishing boat (target %1)").arg(boat_id_)));
  QCOMPARE(alarm->priority, AlertPriority::kAlarm);
  QCOMPARE(alarm->category, AlertCategory::kA);
  QCOMPARE(alarm->state, AlertState::kActiveUnacknowledged);
  const TruthTarget* boat = Named(truth_[99], "fishing boat");
  qInfo("fishing boat: target %d, truth %.0f m; CPA alarm raised at %.1f s: %s", boat_id_,
        boat->range_m, alarm->raised_s, alarm->text.c_str());
  QVERIFY(alarm->raised_s <= truth_[99].time_s);
  QCOMPARE(window_->alert_list()->snapshot().sounding,
           std::optional<AlertPriority>(AlertPriority::kAlarm));

  // It flashes: in the views' marks, lit and dark in turn about every half second.
  QVERIFY(window_->alert_marks().flashing.count(boat_id_));
  QVERIFY(window_->alert_marks().cpa.count(boat_id_));
  QCOMPARE(window_->video_view()->alert_marks(), window_->alert_marks());
  QCOMPARE(window_->plan_view()->alert_marks().flashing, window_->alert_marks().flashing);
  TargetTableModel* table = window_->target_table()->target_model();
  bool lit = false, dark = false;
  QElapsedTimer watching;
  watching.start();
  while (!(lit && dark) && watching.elapsed() < 5000) {
    QTest::qWait(50);
    const bool on = window_->alert_marks().flash_on;
    const QModelIndex row = table->index(table->RowOf(boat_id_), 0);
    QCOMPARE(!row.data(Qt::BackgroundRole).isNull(), on);  // the row lit with the flash
    (on ? lit : dark) = true;
  }
  QVERIFY2(lit && dark, "the alarmed target does not flash");
  SaveLitShot(QStringLiteral("alerts_day_alarm.png"));
  window_->SetPalette(Palette::kNight);
  QApplication::processEvents();
  SaveLitShot(QStringLiteral("alerts_night_alarm.png"));
  window_->SetPalette(Palette::kDay);
  QApplication::processEvents();
}

void AlertDisplayTest::NoCpaAlarmForTheFerryOrTheContainerShip() {
  for (const std::string name : {"ferry", "container ship"}) {
    const int id = TargetOf(name, 99);
    QVERIFY2(id > 0, name.c_str());
    QVERIFY2(!CpaAlarmOf(id), qPrintable(QStringLiteral("a CPA alarm for the %1 (target %2)")
                                             .arg(QString::fromStdString(name))
                                             .arg(id)));
  }
}

void AlertDisplayTest::TankerOutsideTheViewAlarmsByItsAis() {
  // The tanker to starboard converges to pass 0.17 NM off, outside the cameras' view: only its
  // AIS tells, and its station's alarm stands in the list and lights its triangle.
  const TruthTarget* tanker = Named(truth_[99], "tanker to starboard");
  QVERIFY(tanker && tanker->bearing_deg > 40.0);  // the view spans +-21.5 deg
  constexpr uint32_t kTankerMmsi = 219004567;
  const Alert* alarm = window_->alert_list()->model()->Find(
      {static_cast<int>(AlertKind::kAisCpaTcpa), AisAlertInstance(kTankerMmsi)});
  QVERIFY2(alarm, "no AIS CPA/TCPA alarm for the tanker to starboard");
  QCOMPARE(alarm->priority, AlertPriority::kAlarm);
  QCOMPARE(alarm->state, AlertState::kActiveUnacknowledged);
  QVERIFY2(QString::fromStdString(alarm->text).startsWith(QStringLiteral("AIS ")),
           alarm->text.c_str());
  QVERIFY(window_->plan_view()->alert_marks().stations.count(kTankerMmsi));
  // The ferry's and the container ship's stations raise none (their CPAs are wide).
  for (const uint32_t mmsi : {211876540u, 636012345u}) {
    QVERIFY(!window_->alert_list()->model()->Find(
        {static_cast<int>(AlertKind::kAisCpaTcpa), AisAlertInstance(mmsi)}));
  }
}

void AlertDisplayTest::AcknowledgeWhilePausedStopsTheFlashing() {
  QVERIFY(!window_->playing());
  const qint64 shown = window_->shown_frame()->index;
  AlertList* list = window_->alert_list();
  list->Select({kCpaTcpa, boat_id_});
  QCOMPARE(list->AcknowledgeTarget()->instance, boat_id_);
  auto* acknowledge = list->findChild<QPushButton*>(QStringLiteral("acknowledge_button"));
  QVERIFY(acknowledge && acknowledge->isEnabled());
  QTest::mouseClick(acknowledge, Qt::LeftButton);
  // Shown at once, from the processing thread, without a new frame.
  QTRY_COMPARE_WITH_TIMEOUT(CpaAlarmOf(boat_id_)->state, AlertState::kActiveAcknowledged, kShortMs);
  QCOMPARE(window_->shown_frame()->index, shown);
  QVERIFY(!window_->alert_marks().flashing.count(boat_id_));
  QVERIFY(window_->alert_marks().alerted.count(boat_id_));  // steady in the alarm's colour
  QVERIFY(window_->alert_marks().cpa.count(boat_id_));      // its CPA point still drawn
  QVERIFY(!window_->plan_view()->alert_marks().flashing.count(boat_id_));
  TargetTableModel* table = window_->target_table()->target_model();
  const QModelIndex row = table->index(table->RowOf(boat_id_), 0);
  for (int i = 0; i < 3; ++i) {  // steady through both phases of the flash
    QVERIFY(row.data(Qt::BackgroundRole).isNull());
    QCOMPARE(row.data(Qt::ForegroundRole).value<QBrush>().color(),
             ColorsFor(CurrentPalette()).alert_alarm);
    QTest::qWait(MainWindow::kFlashHalfPeriodMs);
  }
  SaveLitShot(QStringLiteral("alerts_day_acknowledged.png"));
  // The pipeline keeps it: the next frame's result says acknowledged too.
  window_->Step(1);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, shown + 1, kShortMs);
  QVERIFY(CpaAlarmOf(boat_id_));
  QCOMPARE(CpaAlarmOf(boat_id_)->state, AlertState::kActiveAcknowledged);
  QVERIFY(!window_->alert_marks().flashing.count(boat_id_));
}

void AlertDisplayTest::SuppressedTargetIsMarkedAndRaisesNothing() {
  const qint64 shown = window_->shown_frame()->index;
  emit window_->target_table()->SuppressAlertsRequested(boat_id_, true);
  QTRY_VERIFY_WITH_TIMEOUT(window_->alert_marks().suppressed.count(boat_id_), kShortMs);
  TargetTableModel* table = window_->target_table()->target_model();
  QVERIFY2(table->index(table->RowOf(boat_id_), TargetTableModel::kState)
               .data()
               .toString()
               .contains(QStringLiteral("alerts suppressed")),
           "the suppressed target is not marked in the table");
  // Its condition is gone from the next frame: the acknowledged alarm goes back to normal.
  window_->Step(1);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, shown + 1, kShortMs);
  QVERIFY(!CpaAlarmOf(boat_id_));
  QVERIFY(window_->alert_marks().suppressed.count(boat_id_));
  emit window_->target_table()->SuppressAlertsRequested(boat_id_, false);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->alert_marks().suppressed.count(boat_id_), kShortMs);
}

void AlertDisplayTest::SoundIsOffWithoutAnAudioDevice() {
  if (window_->alert_sound()->available()) QSKIP("this machine has an audio output");
  QVERIFY2(window_->sound_status_text().startsWith(QStringLiteral("Sound off")),
           qPrintable(window_->sound_status_text()));
  QVERIFY2(window_->alert_list()->summary_text().contains(QStringLiteral("sound off")),
           qPrintable(window_->alert_list()->summary_text()));
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::AlertDisplayTest>(argc, argv);
}

#include "alert_display_test.moc"
