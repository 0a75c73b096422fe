// PlayerWindow in a real window (run under xvfb-run, the default xcb platform): opens a small
// generated recording, steps, seeks and plays, checks what is on screen, saves a screenshot to
// $LOOKOUT_TEST_OUTPUT, and opens missing and corrupt recordings without a crash or a modal
// dialog.

#include "gui/player_window.h"

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/io/stereo_frame.h"
#include "gui/image_convert.h"
#include "gui/stereo_view.h"

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout::gui {
namespace {

constexpr int kFrames = 6;
constexpr int kWidthPx = 160;
constexpr int kHeightPx = 120;
constexpr double kFps = 5.0;
constexpr int kTimeoutMs = 20000;  // generous: the machine is shared

// Grey level of the index patch in frame `index`, so the test can tell frames apart on screen.
int PatchLevel(int64_t index) { return 20 + 35 * static_cast<int>(index); }

// Left frames are red, right frames blue (BGR in OpenCV), each with a grey patch at the top
// left whose level encodes the frame index, and a white bar that moves.
StereoFrame MakeFrame(int64_t index) {
  StereoFrame frame;
  frame.index = index;
  frame.left_time_s = static_cast<double>(index) / kFps;
  frame.right_time_s = frame.left_time_s;
  frame.left = cv::Mat(kHeightPx, kWidthPx, CV_8UC3, cv::Scalar(30, 40, 200));
  frame.right = cv::Mat(kHeightPx, kWidthPx, CV_8UC3, cv::Scalar(200, 60, 30));
  // Noise makes the lossless videos big enough that damaging their middle hits frame data.
  cv::RNG rng(static_cast<uint64_t>(index) + 1);
  cv::Mat noise(kHeightPx, kWidthPx, CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
  frame.left += noise;
  frame.right += noise;
  const cv::Scalar grey = cv::Scalar::all(PatchLevel(index));
  for (cv::Mat* image : {&frame.left, &frame.right}) {
    cv::rectangle(*image, cv::Rect(0, 0, 24, 24), grey, cv::FILLED);
    cv::rectangle(*image, cv::Rect(30 + 15 * static_cast<int>(index), 80, 8, 30),
                  cv::Scalar::all(255), cv::FILLED);
  }
  return frame;
}

void WriteRecording(const std::string& dir) {
  RecordingInfo info;
  info.source = "test:player_window_test";
  info.fps = kFps;
  info.width_px = kWidthPx;
  info.height_px = kHeightPx;
  const StereoRig rig = MakeStandardRig(2.0, 10.0, Intrinsics::FromHfov(kWidthPx, kHeightPx, 40.0));
  RecordingWriter writer(dir, info, RigToYaml(rig));
  for (int64_t i = 0; i < kFrames; ++i) writer.Write(MakeFrame(i));
  writer.Close();
}

bool Near(int a, int b, int tolerance = 8) { return std::abs(a - b) <= tolerance; }

// Texts of the status bar's labels, joined.
QString StatusText(PlayerWindow& window) {
  QStringList texts;
  for (const QLabel* label : window.statusBar()->findChildren<QLabel*>()) {
    texts << label->text();
  }
  return texts.join(QLatin1Char('|'));
}

}  // namespace

class PlayerWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void MatToQImageKeepsColours();
  void OpensStepsSeeksAndPlays();
  void MissingRecordingReportsError();
  void CorruptRecordingReportsError();
  void FailedOpenKeepsPreviousRecording();
  void UndecodableFrameReportsError();

 private:
  // A shown window with dialogs off, that has opened `dir` and shows its first frame.
  void OpenGood(PlayerWindow& window);

  QTemporaryDir temp_;
  QString good_dir_;
  QString corrupt_dir_;
  QString damaged_dir_;
  QString output_dir_;
};

void PlayerWindowTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);  // keep QSettings away from the user's
  QVERIFY(temp_.isValid());
  good_dir_ = temp_.filePath(QStringLiteral("good"));
  WriteRecording(good_dir_.toStdString());

  // Looks like a recording, but its files are garbage.
  corrupt_dir_ = temp_.filePath(QStringLiteral("corrupt"));
  QVERIFY(QDir().mkpath(corrupt_dir_));
  const auto write = [this](const char* name, const std::string& text) {
    std::ofstream(QDir(corrupt_dir_).filePath(QString::fromLatin1(name)).toStdString(),
                  std::ios::binary)
        << text;
  };
  write(recording_files::kInfo, "format_version: [not, a, number\n  fps: {{{\n");
  write(recording_files::kLeftVideo, std::string(4096, '\x5a'));
  write(recording_files::kRightVideo, std::string(4096, '\xa5'));
  write(recording_files::kFrames, "index,left_time_s,right_time_s\n0,zero,nil\n");

  // A good recording whose left video is damaged in the middle: it opens, then a frame fails.
  damaged_dir_ = temp_.filePath(QStringLiteral("damaged"));
  WriteRecording(damaged_dir_.toStdString());
  QFile left_video(QDir(damaged_dir_).filePath(QString::fromLatin1(recording_files::kLeftVideo)));
  QVERIFY(left_video.open(QIODevice::ReadWrite));
  const qint64 size = left_video.size();
  QVERIFY(left_video.seek(size * 2 / 5));
  left_video.write(QByteArray(static_cast<int>(size / 5), '\x55'));
  left_video.close();

  const QByteArray env = qgetenv("LOOKOUT_TEST_OUTPUT");
  output_dir_ = env.isEmpty() ? QDir::temp().filePath(QStringLiteral("lookout-test-output"))
                              : QString::fromLocal8Bit(env);
  QVERIFY(QDir().mkpath(output_dir_));
}

void PlayerWindowTest::MatToQImageKeepsColours() {
  const cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 250));  // B, G, R
  const QImage image = MatToQImage(bgr);
  QCOMPARE(image.size(), QSize(3, 2));
  QCOMPARE(QColor(image.pixel(2, 1)), QColor(250, 20, 10));
  const cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(77));
  QCOMPARE(QColor(MatToQImage(grey).pixel(1, 1)), QColor(77, 77, 77));
  QVERIFY(MatToQImage(cv::Mat()).isNull());
  QVERIFY(MatToQImage(cv::Mat(2, 2, CV_32FC1)).isNull());
}

void PlayerWindowTest::OpenGood(PlayerWindow& window) {
  window.SetErrorDialogsEnabled(false);
  window.resize(900, 500);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QSignalSpy opened(&window, &PlayerWindow::RecordingOpened);
  window.OpenRecording(good_dir_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kTimeoutMs);
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{0}, kTimeoutMs);
  QCOMPARE(window.frame_count(), qint64{kFrames});
}

void PlayerWindowTest::OpensStepsSeeksAndPlays() {
  PlayerWindow window;
  OpenGood(window);
  if (QTest::currentTestFailed()) return;
  QVERIFY(window.last_error().isEmpty());

  window.StepForward();
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{1}, kTimeoutMs);
  window.StepForward();
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{2}, kTimeoutMs);
  window.StepBackward();
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{1}, kTimeoutMs);
  QVERIFY2(StatusText(window).contains(QStringLiteral("Frame 2/6")),
           qPrintable(StatusText(window)));

  // The view holds frame 1's images, in the right colours (BGR became RGB).
  const QImage left = window.view()->left_image();
  const QImage right = window.view()->right_image();
  QCOMPARE(left.size(), QSize(kWidthPx, kHeightPx));
  QVERIFY(Near(qGray(left.pixel(10, 10)), PatchLevel(1)));
  const QColor left_sea(left.pixel(kWidthPx - 10, 40));
  const QColor right_sea(right.pixel(kWidthPx - 10, 40));
  QVERIFY2(left_sea.red() > 150 && left_sea.blue() < 80, qPrintable(left_sea.name()));
  QVERIFY2(right_sea.blue() > 150 && right_sea.red() < 80, qPrintable(right_sea.name()));

  window.SeekTo(4);
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{4}, kTimeoutMs);
  QVERIFY(Near(qGray(window.view()->left_image().pixel(10, 10)), PatchLevel(4)));

  // Play to the end as fast as possible.
  QSignalSpy ended(&window, &PlayerWindow::EndReached);
  window.SetFastPlayback(true);
  window.Play();
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kTimeoutMs);
  QCOMPARE(window.current_frame_index(), qint64{kFrames - 1});
  QTRY_VERIFY_WITH_TIMEOUT(!window.playing(), kTimeoutMs);
  QVERIFY2(StatusText(window).contains(QStringLiteral("Frame 6/6")),
           qPrintable(StatusText(window)));

  // What is on screen: each image drawn with its aspect kept, in its colours.
  window.view()->repaint();
  const QRect left_rect = window.view()->left_rect();
  const QRect right_rect = window.view()->right_rect();
  QVERIFY(!left_rect.isEmpty() && !right_rect.isEmpty());
  QVERIFY(left_rect.right() < right_rect.left());
  const double aspect = static_cast<double>(left_rect.width()) / left_rect.height();
  QVERIFY2(std::abs(aspect - static_cast<double>(kWidthPx) / kHeightPx) < 0.03,
           qPrintable(QString::number(aspect)));
  const QImage shot = window.grab().toImage();
  const QPoint view_origin = window.view()->mapTo(&window, QPoint(0, 0));
  const QColor on_screen_left(shot.pixel(view_origin + left_rect.center() + QPoint(0, -20)));
  const QColor on_screen_right(shot.pixel(view_origin + right_rect.center() + QPoint(0, -20)));
  QVERIFY2(on_screen_left.red() > 150 && on_screen_left.blue() < 80,
           qPrintable(on_screen_left.name()));
  QVERIFY2(on_screen_right.blue() > 150 && on_screen_right.red() < 80,
           qPrintable(on_screen_right.name()));
  const QString shot_path = QDir(output_dir_).filePath(QStringLiteral("player_window.png"));
  QVERIFY2(shot.save(shot_path), qPrintable(shot_path));
  qInfo("screenshot: %s", qPrintable(shot_path));
}

void PlayerWindowTest::MissingRecordingReportsError() {
  PlayerWindow window;
  window.SetErrorDialogsEnabled(false);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QSignalSpy errors(&window, &PlayerWindow::ErrorReported);
  const QString missing = temp_.filePath(QStringLiteral("no-such-recording"));
  window.OpenRecording(missing);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, kTimeoutMs);
  const QString message = errors.front().front().toString();
  QVERIFY2(message.contains(QStringLiteral("no-such-recording")), qPrintable(message));
  QCOMPARE(window.statusBar()->currentMessage(), message);
  QCOMPARE(window.current_frame_index(), qint64{-1});
  window.StepForward();  // nothing open: harmless
  window.Play();
  QTest::qWait(100);
  QCOMPARE(window.current_frame_index(), qint64{-1});
}

void PlayerWindowTest::CorruptRecordingReportsError() {
  PlayerWindow window;
  window.SetErrorDialogsEnabled(false);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QSignalSpy errors(&window, &PlayerWindow::ErrorReported);
  window.OpenRecording(corrupt_dir_);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, kTimeoutMs);
  const QString message = errors.front().front().toString();
  QVERIFY2(message.contains(QStringLiteral("corrupt")), qPrintable(message));
  QCOMPARE(window.frame_count(), qint64{0});
}

void PlayerWindowTest::FailedOpenKeepsPreviousRecording() {
  PlayerWindow window;
  OpenGood(window);
  if (QTest::currentTestFailed()) return;
  QSignalSpy errors(&window, &PlayerWindow::ErrorReported);
  window.OpenRecording(corrupt_dir_);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, kTimeoutMs);
  // Still the good recording, still usable.
  QCOMPARE(window.frame_count(), qint64{kFrames});
  window.StepForward();
  QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{1}, kTimeoutMs);
}

void PlayerWindowTest::UndecodableFrameReportsError() {
  PlayerWindow window;
  window.SetErrorDialogsEnabled(false);
  window.SetFastPlayback(true);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QSignalSpy opened(&window, &PlayerWindow::RecordingOpened);
  QSignalSpy errors(&window, &PlayerWindow::ErrorReported);
  QSignalSpy ended(&window, &PlayerWindow::EndReached);
  window.OpenRecording(damaged_dir_);
  QTRY_VERIFY_WITH_TIMEOUT(opened.count() + errors.count() > 0, kTimeoutMs);
  if (errors.isEmpty()) {  // the damage was found while playing, not when opening
    window.Play();
    QTRY_VERIFY_WITH_TIMEOUT(errors.count() + ended.count() > 0, kTimeoutMs);
  }
  QCOMPARE(errors.count(), 1);
  QCOMPARE(ended.count(), 0);
  const QString message = errors.front().front().toString();
  QVERIFY2(message.contains(QStringLiteral("damaged")), qPrintable(message));
  QTRY_VERIFY_WITH_TIMEOUT(!window.playing(), kTimeoutMs);
  // Still usable: the frames before the damage can be shown again.
  if (!opened.isEmpty()) {
    window.SeekTo(0);
    QTRY_COMPARE_WITH_TIMEOUT(window.current_frame_index(), qint64{0}, kTimeoutMs);
  }
}

}  // namespace lookout::gui

QTEST_MAIN(lookout::gui::PlayerWindowTest)
#include "player_window_test.moc"
