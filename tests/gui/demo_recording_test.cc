// EnsureDemoRecording: generates the demo from the bundled scenario behind a progress dialog,
// reuses it once made, and leaves nothing behind when cancelled. The scenario and the data
// folder are redirected ($LOOKOUT_DATA_DIR, $XDG_DATA_HOME) to a temporary folder, with a tiny
// scenario so the test stays quick.

#include "gui/demo_recording.h"

#include "core/io/recording.h"

#include <fstream>
#include <string>

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QProgressDialog>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

namespace lookout::gui {
namespace {

// A small scene: 160x90 pixels, one ship; `duration_s` at 10 frames per second.
std::string TinyScenario(double duration_s) {
  return "duration_s: " + std::to_string(duration_s) +
         "\n"
         "fps: 10\n"
         "rig:\n"
         "  camera: {width_px: 160, height_px: 90, hfov_deg: 43}\n"
         "targets:\n"
         "  - {name: ship, type: cargo, length_m: 120, start: {x_m: 0, z_m: 1500}, "
         "course_deg: 90, speed_kn: 10}\n";
}

}  // namespace

class DemoRecordingTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void GeneratesOnceThenReuses();
  void CancelLeavesNothingBehind();

 private:
  void WriteScenario(double duration_s);

  QTemporaryDir temp_;
  QString data_dir_;
  QString xdg_dir_;
};

void DemoRecordingTest::init() {
  QVERIFY(temp_.isValid());
  const QString name = QString::fromLatin1(QTest::currentTestFunction());
  data_dir_ = temp_.filePath(name + QStringLiteral("/data"));
  xdg_dir_ = temp_.filePath(name + QStringLiteral("/xdg"));
  QVERIFY(QDir().mkpath(data_dir_ + QStringLiteral("/scenarios")));
  QVERIFY(QDir().mkpath(xdg_dir_));
  qputenv("LOOKOUT_DATA_DIR", QFile::encodeName(data_dir_));
  qputenv("XDG_DATA_HOME", QFile::encodeName(xdg_dir_));
}

void DemoRecordingTest::WriteScenario(double duration_s) {
  std::ofstream(QDir(data_dir_).filePath(QStringLiteral("scenarios/demo.yaml")).toStdString())
      << TinyScenario(duration_s);
}

void DemoRecordingTest::GeneratesOnceThenReuses() {
  WriteScenario(0.5);
  const QString expected = xdg_dir_ + QStringLiteral("/lookout/demo");
  QCOMPARE(DemoRecordingDir(), expected);
  QVERIFY(!RecordingExists(expected));

  const DemoResult made = EnsureDemoRecording(nullptr);
  QVERIFY2(made.ok, qPrintable(made.error));
  QCOMPARE(made.dir, expected);
  QVERIFY(RecordingExists(expected));
  QVERIFY(!QFileInfo::exists(expected + QStringLiteral(".partial")));
  RecordingReader reader(expected.toStdString());
  QCOMPARE(reader.frame_count(), int64_t{5});

  // Present: no dialog, no regeneration.
  const QDateTime stamp =
      QFileInfo(expected + QStringLiteral("/") + recording_files::kInfo).lastModified();
  const DemoResult again = EnsureDemoRecording(nullptr);
  QVERIFY(again.ok);
  QCOMPARE(QFileInfo(expected + QStringLiteral("/") + recording_files::kInfo).lastModified(),
           stamp);
}

void DemoRecordingTest::CancelLeavesNothingBehind() {
  WriteScenario(600.0);  // 6000 frames: far more than it renders before the cancel
  bool dialog_seen = false;
  QTimer cancel_when_progressing;
  connect(&cancel_when_progressing, &QTimer::timeout, this, [&] {
    for (QWidget* widget : QApplication::topLevelWidgets()) {
      auto* dialog = qobject_cast<QProgressDialog*>(widget);
      if (!dialog || !dialog->isVisible()) continue;
      dialog_seen = true;
      if (dialog->value() < 2) continue;
      const QByteArray out = qgetenv("LOOKOUT_TEST_OUTPUT");
      const QString out_dir = out.isEmpty()
                                  ? QDir::temp().filePath(QStringLiteral("lookout-test-output"))
                                  : QString::fromLocal8Bit(out);
      QDir().mkpath(out_dir);
      dialog->grab().save(QDir(out_dir).filePath(QStringLiteral("demo_progress.png")));
      auto* cancel_button = dialog->findChild<QPushButton*>();
      QVERIFY(cancel_button);
      cancel_button->click();
    }
  });
  cancel_when_progressing.start(20);

  const DemoResult result = EnsureDemoRecording(nullptr);
  QVERIFY(dialog_seen);
  QVERIFY(result.cancelled);
  QVERIFY(!result.ok);
  QVERIFY(result.dir.isEmpty());
  const QString demo = xdg_dir_ + QStringLiteral("/lookout/demo");
  QVERIFY(!QFileInfo::exists(demo));
  QVERIFY(!QFileInfo::exists(demo + QStringLiteral(".partial")));
}

}  // namespace lookout::gui

QTEST_MAIN(lookout::gui::DemoRecordingTest)
#include "demo_recording_test.moc"
