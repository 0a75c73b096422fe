// The main window on live cameras (issue 8), in a real window: the two "cameras" are the
// demo recording's left.mkv and right.mkv read as `file:` sources (each at its frame rate, as
// a camera delivers), the rig is the recording's calibration.yaml. Connect through the dialog,
// frames and targets arrive; 3 s recorded and read back with the core RecordingReader; a
// recording that cannot start is reported; a camera that does not exist is named in the
// status bar while the other goes on; closing while live and recording is clean. Screenshots
// while live (tracking, recording, a camera lost) go to $LOOKOUT_TEST_OUTPUT.

#include "core/io/recording.h"
#include "gui/connect_cameras_dialog.h"
#include "gui/live_bar.h"
#include "gui/live_session.h"
#include "gui/main_window.h"
#include "gui/settings.h"
#include "gui/target_table.h"
#include "gui/target_table_model.h"
#include "gui/video_view.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "live_test_support.h"
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>

namespace lookout::gui {
namespace {

constexpr int kDemoFrames = 110;     // shared with main_window_test (rendered once)
constexpr int kLongMs = 150 * 1000;  // tracking on a shared, loaded machine
constexpr int kShortMs = 30 * 1000;
constexpr int kRecordMs = 3000;

std::string FileText(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The GUI thread answers: a zero timer fires soon (generous: the machine is shared).
bool Responsive() {
  bool fired = false;
  QTimer::singleShot(0, [&fired] { fired = true; });
  QElapsedTimer clock;
  clock.start();
  while (!fired && clock.elapsed() < 2000) QTest::qWait(10);
  return fired;
}

}  // namespace

class LiveWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void ConnectsThroughTheDialogAndTracksTargets();
  void RecordsThreeSecondsThatReadBack();
  void RecordingThatCannotStartIsReported();
  void MissingCameraIsNamedWhileTheOtherGoesOn();
  void ClosesCleanlyWhileLiveAndRecording();
  void cleanupTestCase() { window_.reset(); }

 private:
  std::unique_ptr<MainWindow> NewWindow();
  void SaveShot(MainWindow* window, const QString& name);

  std::unique_ptr<MainWindow> window_;
  LiveConnection cameras_;
  QTemporaryDir temp_;
};

void LiveWindowTest::initTestCase() {
  QSettings().clear();
  QVERIFY(temp_.isValid());
  cameras_ = testing::DemoCameras(kDemoFrames);
  window_ = NewWindow();
}

std::unique_ptr<MainWindow> LiveWindowTest::NewWindow() {
  auto window = std::make_unique<MainWindow>();
  window->SetErrorDialogsEnabled(false);
  window->resize(1600, 900);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  return window;
}

void LiveWindowTest::SaveShot(MainWindow* window, const QString& name) {
  window->PresentNow();
  QVERIFY(window->grab().save(QDir(testing::OutputDir()).filePath(name)));
}

void LiveWindowTest::ConnectsThroughTheDialogAndTracksTargets() {
  QVERIFY(window_);
  auto* dialog = qobject_cast<ConnectCamerasDialog*>(window_->OpenConnectDialog());
  QVERIFY(dialog);
  dialog->SetConnection(cameras_);
  QVERIFY(dialog->can_connect());
  QSignalSpy opened(window_.get(), &MainWindow::LiveOpened);
  QPushButton* connect = nullptr;
  for (QPushButton* button : dialog->findChildren<QPushButton*>()) {
    if (button->text() == QStringLiteral("Connect")) connect = button;
  }
  QVERIFY(connect);
  QTest::mouseClick(connect, Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  QVERIFY(window_->live());
  QCOMPARE(QSettings().value(settings::kLiveRig).toString(), cameras_.rig_path);

  // Frames of both cameras, then the simulator's ships in the target table.
  QTRY_VERIFY_WITH_TIMEOUT(window_->shown_frame() && !window_->shown_frame()->left.isNull() &&
                               !window_->shown_frame()->right.isNull(),
                           kShortMs);
  TargetTableModel* model = window_->target_table()->target_model();
  const auto tracking = [model] {
    for (const Target& target : model->targets()) {
      if (target.state == TrackState::kTracking) return true;
    }
    return false;
  };
  QTRY_VERIFY_WITH_TIMEOUT(tracking(), kLongMs);
  QVERIFY(window_->target_table()->model()->rowCount() > 0);
  for (const Target& target : model->targets()) {
    qInfo("live target %d: %.0f m, bearing %.1f", target.id, target.range_m, target.bearing_deg);
    QVERIFY(target.range_m > 100.0 && target.range_m < 10000.0);
  }
  // The status bar: each camera's rate and the pairing.
  QTRY_VERIFY_WITH_TIMEOUT(window_->live_status_text().contains(QStringLiteral("offset")),
                           kShortMs);
  const QString status = window_->live_status_text();
  qInfo("live status: %s", qPrintable(status));
  QVERIFY2(status.contains(QStringLiteral("L ")) && status.contains(QStringLiteral("fps")),
           qPrintable(status));
  SaveShot(window_.get(), QStringLiteral("main_window_live.png"));
}

void LiveWindowTest::RecordsThreeSecondsThatReadBack() {
  QVERIFY(window_ && window_->live());
  const QString dir = temp_.filePath(QStringLiteral("recordings/three-seconds"));
  QSignalSpy finished(window_.get(), &MainWindow::RecordingFinished);
  auto* bar = window_->findChild<LiveBar*>();
  QVERIFY(bar && bar->isVisible());
  // A file camera loops without a gap (it rewinds at its end): the files' frames go on, and
  // neither camera was ever reopened.
  const std::optional<LiveStatus> before = window_->live()->status();
  QVERIFY(before && before->cameras[0].reconnects == 0 && before->cameras[1].reconnects == 0);
  QElapsedTimer recording;
  recording.start();
  window_->StartRecording(dir);
  QTRY_VERIFY_WITH_TIMEOUT(bar->recording_text().contains(QStringLiteral("REC")), kShortMs);
  QTest::qWait(kRecordMs);
  qInfo("while recording: %s", qPrintable(bar->recording_text()));
  QVERIFY(bar->recording_text().contains(QStringLiteral("free")));
  SaveShot(window_.get(), QStringLiteral("main_window_live_recording.png"));
  window_->StopRecording();
  const double recorded_s = recording.elapsed() / 1000.0;  // from asking to start to asking to stop
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kShortMs);
  const RecorderStatus written = *window_->live()->recording();
  qInfo(
      "recorder: %lld written, %lld dropped (writer behind), %lld single (a camera lost), "
      "%.1f s; cameras: %s",
      static_cast<long long>(written.frames_written),
      static_cast<long long>(written.frames_dropped), static_cast<long long>(written.single_frames),
      written.elapsed_s, qPrintable(window_->live_status_text()));
  QCOMPARE(finished[0][0].toString(), dir);
  QVERIFY2(finished[0][1].toString().isEmpty(), qPrintable(finished[0][1].toString()));
  QVERIFY(!bar->recording_text().contains(QStringLiteral("REC")));

  RecordingReader reader(dir.toStdString());
  const double expected = reader.info().fps * recorded_s;
  qInfo("recorded %lld frames at a nominal %.2f fps in %.2f s (expected about %.0f)",
        static_cast<long long>(reader.frame_count()), reader.info().fps, recorded_s, expected);
  QVERIFY(reader.info().fps > 7.0 && reader.info().fps < 13.0);  // the files' 10 fps
  QVERIFY(reader.frame_count() >= 0.7 * expected && reader.frame_count() <= 1.3 * expected);
  QCOMPARE(reader.info().width_px, 720);
  StereoFrame frame;
  QVERIFY(reader.ReadNext(&frame));
  QVERIFY(!frame.left.empty() && !frame.right.empty());
  QCOMPARE(FileText(QDir(dir).filePath(QStringLiteral("calibration.yaml"))),
           FileText(cameras_.rig_path));
}

void LiveWindowTest::RecordingThatCannotStartIsReported() {
  QVERIFY(window_ && window_->live());
  const QString dir = QStringLiteral("/proc/lookout-no-recordings-here/rec");
  QSignalSpy finished(window_.get(), &MainWindow::RecordingFinished);
  QSignalSpy errors(window_.get(), &MainWindow::ErrorReported);
  window_->StartRecording(dir);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kShortMs);
  const QString why = finished[0][1].toString();
  qInfo("why: %s", qPrintable(why));
  QVERIFY2(why.contains(dir), qPrintable(why));
  QCOMPARE(errors.count(), 1);
  QVERIFY(errors[0][0].toString().startsWith(QStringLiteral("Recording stopped")));
  QVERIFY(Responsive());
}

void LiveWindowTest::MissingCameraIsNamedWhileTheOtherGoesOn() {
  QVERIFY(window_);
  LiveConnection broken = cameras_;
  broken.right = QStringLiteral("v4l2:///dev/video99");
  QSignalSpy opened(window_.get(), &MainWindow::LiveOpened);
  window_->ConnectLive(broken);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  QTRY_VERIFY_WITH_TIMEOUT(window_->live_status_text().contains(QStringLiteral("RIGHT LOST")),
                           kShortMs);
  const QString status = window_->live_status_text();
  qInfo("live status: %s", qPrintable(status));
  QVERIFY2(status.contains(QStringLiteral("/dev/video99")), qPrintable(status));
  QVERIFY2(status.contains(QStringLiteral("retry in")), qPrintable(status));
  // The left camera goes on alone: frames with the right side empty are shown.
  QTRY_VERIFY_WITH_TIMEOUT(window_->shown_frame() && !window_->shown_frame()->left.isNull() &&
                               window_->shown_frame()->right.isNull(),
                           kShortMs);
  QVERIFY(Responsive());
  QSignalSpy shown(window_.get(), &MainWindow::FrameShown);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 3, kShortMs);
  QVERIFY(Responsive());
  SaveShot(window_.get(), QStringLiteral("main_window_live_right_lost.png"));
}

void LiveWindowTest::ClosesCleanlyWhileLiveAndRecording() {
  window_.reset();
  std::unique_ptr<MainWindow> window = NewWindow();
  QVERIFY(window);
  QSignalSpy opened(window.get(), &MainWindow::LiveOpened);
  window->ConnectLive(cameras_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  QTRY_VERIFY_WITH_TIMEOUT(window->shown_frame() != nullptr, kShortMs);
  const QString dir = temp_.filePath(QStringLiteral("recordings/closed-while-recording"));
  window->StartRecording(dir);
  QTRY_VERIFY_WITH_TIMEOUT(
      window->live()->recording() && window->live()->recording()->frames_written >= 5, kShortMs);

  const auto start = std::chrono::steady_clock::now();
  QVERIFY(window->close());
  window.reset();  // joins the source and processing threads; cameras and recorder end there
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  qInfo("closed while live and recording in %.0f ms", ms);
  QVERIFY(ms < kShortMs);
  RecordingReader reader(dir.toStdString());  // closed properly: it opens without repairs
  QVERIFY(reader.frame_count() > 0);
  QVERIFY2(reader.warnings().empty(),
           reader.warnings().empty() ? "" : reader.warnings()[0].c_str());
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::LiveWindowTest>(argc, argv);
}
#include "live_window_test.moc"
