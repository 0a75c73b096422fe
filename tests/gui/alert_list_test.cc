// The alert list and what the views take from the alerts, without a pipeline: rows follow the
// alerts by identifier and instance in the engine's order, the buttons ask for the commands
// the officer means (Acknowledge: the selected alert, else the first unacknowledged one),
// Silence only while something sounds, sound off said; the marks of the target alerts
// (flashing until acknowledged, CPA, suppressed) and the table's suppressed and flashing rows;
// the priority colours far apart in every palette; the generated tones; the live alert log
// (the day's and the recording's, with the alerts standing when a log opens).

#include "gui/alert_list.h"

#include "gui/alert_list_model.h"
#include "gui/alert_marks.h"
#include "gui/alert_sound.h"
#include "gui/alert_symbols.h"
#include "gui/live_alert_log.h"
#include "gui/target_selection.h"
#include "gui/target_table.h"
#include "gui/target_table_model.h"

#include <cstdint>
#include <cstring>

#include "gui_test_support.h"
#include <QImage>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>

namespace lookout::gui {
namespace {

Alert MakeAlert(AlertKind kind, int instance, AlertPriority priority, AlertState state,
                double raised_s) {
  Alert a;
  a.key = {static_cast<int>(kind), instance};
  a.priority = priority;
  a.category = kind == AlertKind::kCpaTcpa ? AlertCategory::kA : AlertCategory::kB;
  a.state = state;
  a.text = "alert " + std::to_string(instance);
  a.raised_s = raised_s;
  return a;
}

// The engine's order for the tests' alerts: alarms first.
AlertSnapshot TwoAlerts() {
  AlertSnapshot s;
  s.time_s = 20.0;
  s.alerts = {MakeAlert(AlertKind::kCpaTcpa, 3, AlertPriority::kAlarm,
                        AlertState::kActiveUnacknowledged, 15.0),
              MakeAlert(AlertKind::kLostTarget, 5, AlertPriority::kWarning,
                        AlertState::kActiveAcknowledged, 12.0)};
  s.sounding = AlertPriority::kAlarm;
  return s;
}

QPushButton* Button(AlertList* list, const char* name) {
  return list->findChild<QPushButton*>(QString::fromLatin1(name));
}

}  // namespace

class AlertListTest : public QObject {
  Q_OBJECT

 private slots:
  void RowsFollowTheAlertsInTheEnginesOrder();
  void ButtonsAskForTheCommands();
  void MarksFlashUntilAcknowledged();
  void TableMarksSuppressedAndFlashingRows();
  void PriorityColoursStayApartInEveryPalette();
  void TonesAreWavFiles();
  void LiveLogGoesToTheDayAndTheRecording();
};

void AlertListTest::RowsFollowTheAlertsInTheEnginesOrder() {
  AlertListModel model;
  AlertSnapshot s = TwoAlerts();
  model.SetAlerts(s.alerts);
  QCOMPARE(model.rowCount(), 2);
  QCOMPARE(model.index(0, AlertListModel::kTime).data().toString(), QStringLiteral("0:15"));
  QCOMPARE(model.index(0, AlertListModel::kText).data().toString(), QStringLiteral("alert 3"));
  QCOMPARE(model.index(0, AlertListModel::kState).data().toString(),
           QStringLiteral("unacknowledged"));
  QCOMPARE(model.index(1, AlertListModel::kPriority).data().toString(), QStringLiteral("Warning"));
  QVERIFY(!model.index(0, AlertListModel::kPriority).data(Qt::DecorationRole).isNull());
  // A new alarm comes first in the engine's order; existing rows stay where they are (the
  // selection survives) and their rank says where they sort.
  Alert newer = MakeAlert(AlertKind::kCpaTcpa, 7, AlertPriority::kAlarm,
                          AlertState::kActiveUnacknowledged, 19.0);
  s.alerts.insert(s.alerts.begin(), newer);
  s.alerts.pop_back();  // the warning went back to normal
  model.SetAlerts(s.alerts);
  QCOMPARE(model.rowCount(), 2);
  QCOMPARE(model.index(0, 0).data(AlertListModel::kInstanceRole).toInt(), 3);
  QCOMPARE(model.index(0, 0).data(AlertListModel::kRankRole).toInt(), 1);
  QCOMPARE(model.index(1, 0).data(AlertListModel::kInstanceRole).toInt(), 7);
  QCOMPARE(model.index(1, 0).data(AlertListModel::kRankRole).toInt(), 0);
  QCOMPARE(FormatAlertTime(3725.0), QStringLiteral("1:02:05"));
}

void AlertListTest::ButtonsAskForTheCommands() {
  AlertList list;
  list.resize(600, 300);
  list.show();
  QVERIFY(QTest::qWaitForWindowExposed(&list));
  QSignalSpy asked(&list, &AlertList::CommandRequested);
  QVERIFY(!Button(&list, "acknowledge_button")->isEnabled());
  QVERIFY(!Button(&list, "silence_button")->isEnabled());
  QCOMPARE(list.summary_text(), QStringLiteral("No alerts"));

  AlertSnapshot s = TwoAlerts();
  list.SetAlerts(s);
  QVERIFY(Button(&list, "acknowledge_button")->isEnabled());
  QVERIFY(Button(&list, "silence_button")->isEnabled());
  QVERIFY2(list.summary_text().contains(QStringLiteral("ALARM sounding")),
           qPrintable(list.summary_text()));
  // Nothing selected: the first unacknowledged one.
  QTest::mouseClick(Button(&list, "acknowledge_button"), Qt::LeftButton);
  QCOMPARE(asked.count(), 1);
  auto command = asked.takeFirst()[0].value<AlertCommand>();
  QCOMPARE(command.kind, AlertCommand::Kind::kAcknowledge);
  QCOMPARE(command.key.instance, 3);
  QCOMPARE(command.from, AlertSource::kThisDisplay);
  // A second unacknowledged alarm, selected: that one.
  s.alerts.push_back(MakeAlert(AlertKind::kGuardZone, 9, AlertPriority::kWarning,
                               AlertState::kActiveUnacknowledged, 18.0));
  list.SetAlerts(s);
  list.Select({static_cast<int>(AlertKind::kGuardZone), 9});
  QTest::mouseClick(Button(&list, "acknowledge_button"), Qt::LeftButton);
  command = asked.takeFirst()[0].value<AlertCommand>();
  QCOMPARE(command.key.identifier, static_cast<int>(AlertKind::kGuardZone));
  QCOMPARE(command.key.instance, 9);
  // The selected one acknowledged already: the first unacknowledged instead.
  list.Select({static_cast<int>(AlertKind::kLostTarget), 5});
  QCOMPARE(list.AcknowledgeTarget()->instance, 3);
  QTest::mouseClick(Button(&list, "acknowledge_all_button"), Qt::LeftButton);
  QCOMPARE(asked.takeFirst()[0].value<AlertCommand>().kind, AlertCommand::Kind::kAcknowledgeAll);
  QTest::mouseClick(Button(&list, "silence_button"), Qt::LeftButton);
  QCOMPARE(asked.takeFirst()[0].value<AlertCommand>().kind, AlertCommand::Kind::kSilenceAll);
  list.SetSilenceSeconds(45.0);
  QCOMPARE(Button(&list, "silence_button")->text(), QStringLiteral("Silence (45 s)"));

  list.SetSoundOffReason(QStringLiteral("no audio output device"));
  QVERIFY2(list.summary_text().contains(QStringLiteral("ALARM (sound off)")),
           qPrintable(list.summary_text()));
  s.suppressed = {4, 6};
  s.sounding.reset();
  list.SetAlerts(s);
  QVERIFY(!Button(&list, "silence_button")->isEnabled());
  QVERIFY2(list.summary_text().contains(QStringLiteral("Alerts suppressed for target 4, 6")),
           qPrintable(list.summary_text()));
  QVERIFY2(list.summary_text().startsWith(QStringLiteral("3 alerts, 2 unacknowledged")),
           qPrintable(list.summary_text()));
  QApplication::processEvents();  // the summary's second line laid out
  QVERIFY(QDir().mkpath(testing::OutputDir()));
  QVERIFY(list.grab().save(QDir(testing::OutputDir()).filePath(QStringLiteral("alert_list.png"))));
}

void AlertListTest::MarksFlashUntilAcknowledged() {
  AlertSnapshot s = TwoAlerts();
  s.alerts.push_back(MakeAlert(AlertKind::kCameraLost, 1, AlertPriority::kAlarm,
                               AlertState::kActiveUnacknowledged, 1.0));  // a camera, no target
  s.suppressed = {8};
  TargetAlertMarks marks = MarksFor(s);
  QCOMPARE(marks.flashing, std::set<int>{3});
  QCOMPARE(marks.cpa, std::set<int>{3});
  QCOMPARE(marks.alerted.size(), size_t{2});
  QCOMPARE(marks.alerted.at(5), AlertPriority::kWarning);
  QCOMPARE(marks.suppressed, std::set<int>{8});
  QVERIFY(!marks.alerted.count(1));
  const DisplayColors& colors = ColorsFor(Palette::kDay);
  QCOMPARE(*marks.ColorOf(3, colors), colors.alert_alarm);
  marks.flash_on = false;
  QVERIFY(!marks.ColorOf(3, colors));                         // the dark phase
  QCOMPARE(*marks.ColorOf(5, colors), colors.alert_warning);  // acknowledged: steady
  QVERIFY(!marks.ColorOf(4, colors));
  // Acknowledged, the alarm stops flashing but stays lit; rectified, it leaves the target.
  s.alerts[0].state = AlertState::kActiveAcknowledged;
  QVERIFY(MarksFor(s).flashing.empty());
  QVERIFY(MarksFor(s).alerted.count(3));
  s.alerts[0].state = AlertState::kRectifiedUnacknowledged;
  QVERIFY(!MarksFor(s).alerted.count(3));
  QVERIFY(!MarksFor(s).cpa.count(3));

  // An AIS station's alarm marks its triangle while no camera target is fused with it, and
  // the camera target once one is.
  AlertSnapshot ais;
  ais.alerts = {MakeAlert(AlertKind::kAisCpaTcpa, AisAlertInstance(636012345),
                          AlertPriority::kAlarm, AlertState::kActiveUnacknowledged, 2.0)};
  AisContact station;
  station.mmsi = 636012345;
  TargetAlertMarks alone = MarksFor(ais, {station});
  QCOMPARE(alone.stations.count(636012345u), size_t{1});
  QCOMPARE(alone.stations_flashing.count(636012345u), size_t{1});
  QVERIFY(alone.alerted.empty());
  QCOMPARE(*alone.StationColorOf(636012345, colors), colors.alert_alarm);
  alone.flash_on = false;
  QVERIFY(!alone.StationColorOf(636012345, colors));
  station.fused_target = 9;
  const TargetAlertMarks fused = MarksFor(ais, {station});
  QVERIFY(fused.stations.empty());
  QCOMPARE(fused.flashing, std::set<int>{9});
  QCOMPARE(fused.cpa, std::set<int>{9});
  QVERIFY(MarksFor(ais).stations.empty());  // the station gone from the picture
}

void AlertListTest::TableMarksSuppressedAndFlashingRows() {
  TargetSelection selection;
  TargetTable table(&selection);
  Target a;
  a.id = 3;
  a.state = TrackState::kTracking;
  a.vector_valid = true;
  Target b = a;
  b.id = 4;
  table.SetTargets({a, b});
  TargetTableModel* model = table.target_model();
  TargetAlertMarks marks = MarksFor(TwoAlerts());
  marks.suppressed = {4};
  table.SetAlertMarks(marks);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const int row3 = model->RowOf(3), row4 = model->RowOf(4);
  QCOMPARE(model->index(row3, 0).data(Qt::BackgroundRole).value<QBrush>().color(),
           colors.alert_alarm);
  QCOMPARE(model->index(row4, TargetTableModel::kState).data().toString(),
           QStringLiteral("tracking, alerts suppressed"));
  QVERIFY(model->index(row4, 0).data(Qt::BackgroundRole).isNull());
  marks.flash_on = false;
  table.SetAlertMarks(marks);
  QVERIFY(model->index(row3, 0).data(Qt::BackgroundRole).isNull());
}

void AlertListTest::PriorityColoursStayApartInEveryPalette() {
  for (const Palette palette : {Palette::kDay, Palette::kDusk, Palette::kNight}) {
    const DisplayColors& c = ColorsFor(palette);
    const QColor priorities[3] = {c.alert_alarm, c.alert_warning, c.alert_caution};
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        QVERIFY2(testing::ColorDistance(priorities[i], priorities[j]) >= 90,
                 qPrintable(QStringLiteral("%1: priorities %2 and %3 too close")
                                .arg(PaletteName(palette))
                                .arg(i)
                                .arg(j)));
      }
      // Each apart from the target colours they light up.
      QVERIFY(testing::ColorDistance(priorities[i], c.target) >= 60);
      QVERIFY(testing::ColorDistance(priorities[i], c.plan_background) >= 150);
    }
    // The symbol is drawn in its colour: the triangle's body below its centre.
    QImage image(40, 40, QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    PaintAlertSymbol(painter, QRectF(0, 0, 40, 40), AlertPriority::kAlarm,
                     AlertState::kActiveUnacknowledged, c);
    painter.end();
    QCOMPARE(QColor(image.pixel(10, 30)).rgb(), c.alert_alarm.rgb());
    QCOMPARE(qAlpha(image.pixel(3, 3)), 0);  // outside the triangle
  }
}

void AlertListTest::TonesAreWavFiles() {
  const QByteArray wav = MakeBeepWav(880.0, 3, 0.15, 0.1, 1.0, 8000);
  QCOMPARE(wav.left(4), QByteArray("RIFF"));
  QCOMPARE(wav.mid(8, 8), QByteArray("WAVEfmt "));
  QCOMPARE(wav.size(), 44 + 8000 * 2);  // one second of 16-bit mono
  int16_t loudest = 0, at_end = 0;
  for (int i = 44; i + 1 < wav.size(); i += 2) {
    int16_t v = 0;
    std::memcpy(&v, wav.constData() + i, 2);
    loudest = std::max<int16_t>(loudest, v);
    if (i >= wav.size() - 200) at_end = std::max<int16_t>(at_end, v);
  }
  QVERIFY(loudest > 15000);      // it sounds
  QCOMPARE(at_end, int16_t{0});  // and ends in the silence before the next round
  // Under Xvfb there is no audio output: sound says it is off instead of failing.
  AlertSound sound;
  if (!sound.available()) QVERIFY(!sound.off_reason().isEmpty());
  sound.SetSounding(AlertPriority::kAlarm);
  QCOMPARE(sound.sounding(), std::optional<AlertPriority>(AlertPriority::kAlarm));
  sound.SetSounding(AlertPriority::kCaution);  // cautions never sound
  QVERIFY(!sound.sounding().has_value());
}

void AlertListTest::LiveLogGoesToTheDayAndTheRecording() {
  QTemporaryDir temp;
  QVERIFY(temp.isValid());
  const std::string day_dir = temp.filePath(QStringLiteral("alerts")).toStdString();
  const std::string recording = temp.filePath(QStringLiteral("rec")).toStdString();
  QVERIFY(QDir().mkpath(QString::fromStdString(recording)));
  LiveAlertLog log(day_dir);
  const QDate day(2024, 5, 31);
  QCOMPARE(DayLogName(day), std::string("alerts-2024-05-31.csv"));

  FrameResult first;  // a lost camera raised, not recording
  first.time_s = 1.0;
  Alert camera = MakeAlert(AlertKind::kCameraLost, 1, AlertPriority::kAlarm,
                           AlertState::kActiveUnacknowledged, 1.0);
  first.alerts = {camera};
  first.alert_changes = {{1.0, camera, "raised"}};
  QCOMPARE(log.Log(first, "", day), std::string());
  QCOMPARE(log.recording_log_path(), std::string());

  FrameResult second;  // recording starts; a CPA alarm is raised in the same frame
  second.time_s = 2.0;
  Alert cpa = MakeAlert(AlertKind::kCpaTcpa, 3, AlertPriority::kAlarm,
                        AlertState::kActiveUnacknowledged, 2.0);
  second.alerts = {cpa, camera};
  second.alert_changes = {{2.0, cpa, "raised"}};
  QCOMPARE(log.Log(second, recording, day), std::string());

  const std::vector<AlertChange> day_rows = ReadAlertLog(log.day_log_path());
  QCOMPARE(day_rows.size(), size_t{2});  // every change, once
  QCOMPARE(day_rows[1].alert.key.instance, 3);
  const std::vector<AlertChange> recording_rows = ReadAlertLog(recording + "/alerts.csv");
  QCOMPARE(recording_rows.size(), size_t{2});  // the camera alarm standing, then the change
  QCOMPARE(recording_rows[0].cause, std::string("standing"));
  QCOMPARE(recording_rows[0].alert.key.identifier, static_cast<int>(AlertKind::kCameraLost));
  QCOMPARE(recording_rows[1].cause, std::string("raised"));

  // A log that cannot be written is said once, and the watch goes on.
  LiveAlertLog broken(
      temp.filePath(QStringLiteral("alerts/alerts-2024-05-31.csv/sub")).toStdString());
  QVERIFY(!broken.Log(first, "", day).empty());
  QCOMPARE(broken.Log(first, "", day), std::string());
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::AlertListTest>(argc, argv);
}

#include "alert_list_test.moc"
