// The connect dialog (issue 8): a camera's Test shows a preview, its size and measured frame
// rate (the demo recording's videos read as `file:` cameras); with both tested, their offset;
// a camera that does not exist is named with the error while the dialog stays responsive; a
// rig for another image size is named and keeps Connect disabled; recent specs are kept.

#include "gui/connect_cameras_dialog.h"

#include "core/geometry/rig_io.h"
#include "gui/settings.h"

#include <cmath>
#include <fstream>

#include "live_test_support.h"
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>

namespace lookout::gui {
namespace {

constexpr int kDemoFrames = 110;  // shared with the other GUI tests (rendered once)
constexpr int kShortMs = 30 * 1000;

// The rate in a test's text: "Streaming: 720×480 px at 10.0 fps"; -1 when there is none.
double MeasuredFps(const QString& text) {
  const QRegularExpressionMatch match =
      QRegularExpression(QStringLiteral("at ([0-9.]+) fps")).match(text);
  return match.hasMatch() ? match.captured(1).toDouble() : -1.0;
}

// The Test buttons in order, left camera first.
QPushButton* TestButton(ConnectCamerasDialog* dialog, int side) {
  QList<QPushButton*> tests;
  for (QPushButton* b : dialog->findChildren<QPushButton*>()) {
    if (b->text() == QStringLiteral("Test")) tests << b;
  }
  return side < tests.size() ? tests[side] : nullptr;
}

}  // namespace

class ConnectCamerasDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void TestShowsPreviewSizeRateAndOffset();
  void MissingCameraShowsItsErrorAndStaysResponsive();
  void RigOfAnotherSizeIsNamedAndBlocksConnect();
  void ConnectRemembersTheSpecs();

 private:
  LiveConnection cameras_;
  QTemporaryDir temp_;
};

void ConnectCamerasDialogTest::initTestCase() {
  QSettings().clear();
  QVERIFY(temp_.isValid());
  cameras_ = testing::DemoCameras(kDemoFrames);
}

void ConnectCamerasDialogTest::TestShowsPreviewSizeRateAndOffset() {
  ConnectCamerasDialog dialog;
  dialog.SetConnection(cameras_);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  QPushButton* left_test = TestButton(&dialog, 0);
  QVERIFY(left_test);
  QTest::mouseClick(left_test, Qt::LeftButton);  // opens off the GUI thread
  QCOMPARE(left_test->text(), QStringLiteral("Stop test"));
  dialog.Test(Side::kRight);
  // The files play at 10 fps; the rate is measured over two seconds.
  QTRY_VERIFY_WITH_TIMEOUT(dialog.test_text(Side::kLeft).contains(QStringLiteral("720×480 px")),
                           kShortMs);
  QTRY_VERIFY_WITH_TIMEOUT(std::fabs(MeasuredFps(dialog.test_text(Side::kLeft)) - 10.0) <= 1.0,
                           kShortMs);
  QTRY_VERIFY_WITH_TIMEOUT(dialog.offset_text().contains(QStringLiteral("ms ±")), kShortMs);
  qInfo("left: %s; offset: %s", qPrintable(dialog.test_text(Side::kLeft)),
        qPrintable(dialog.offset_text()));
  bool has_preview = false;
  for (QLabel* label : dialog.findChildren<QLabel*>()) {
    if (!label->pixmap(Qt::ReturnByValue).isNull()) has_preview = true;
  }
  QVERIFY(has_preview);
  QVERIFY(dialog.message().isEmpty());  // the rig's size is the cameras'
  QVERIFY(dialog.can_connect());
  QVERIFY(dialog.grab().save(
      QDir(testing::OutputDir()).filePath(QStringLiteral("connect_cameras.png"))));
}

void ConnectCamerasDialogTest::MissingCameraShowsItsErrorAndStaysResponsive() {
  ConnectCamerasDialog dialog;
  LiveConnection broken = cameras_;
  broken.right = QStringLiteral("v4l2:///dev/video99");
  dialog.SetConnection(broken);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  dialog.Test(Side::kRight);
  QTRY_VERIFY_WITH_TIMEOUT(dialog.test_text(Side::kRight).contains(QStringLiteral("Not streaming")),
                           kShortMs);
  const QString text = dialog.test_text(Side::kRight);
  qInfo("right: %s", qPrintable(text));
  QVERIFY(text.contains(QStringLiteral("v4l2:///dev/video99")));  // names the source
  QVERIFY(text.contains(QStringLiteral("no such device")));
  // Still answering: typing into the other camera's field works at once.
  auto* left_field = dialog.findChildren<QComboBox*>().value(0);
  QVERIFY(left_field);
  left_field->setCurrentText(QStringLiteral("rtsp://example.invalid/stream"));
  QTest::qWait(50);
  QCOMPARE(dialog.connection().left, QStringLiteral("rtsp://example.invalid/stream"));
  // A spec that does not parse is named at once.
  left_field->setCurrentText(QStringLiteral("camera-on-the-mast"));
  dialog.Test(Side::kLeft);
  QVERIFY2(dialog.test_text(Side::kLeft).contains(QStringLiteral("camera-on-the-mast")),
           qPrintable(dialog.test_text(Side::kLeft)));
}

void ConnectCamerasDialogTest::RigOfAnotherSizeIsNamedAndBlocksConnect() {
  const QString rig_path = temp_.filePath(QStringLiteral("small_rig.yaml"));
  {
    const StereoRig rig = MakeStandardRig(2.0, 10.0, Intrinsics::FromHfov(160, 120, 40.0));
    std::ofstream(rig_path.toStdString()) << RigToYaml(rig);
  }
  ConnectCamerasDialog dialog;
  LiveConnection wrong = cameras_;
  wrong.rig_path = rig_path;
  dialog.SetConnection(wrong);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  dialog.Test(Side::kLeft);
  QTRY_VERIFY_WITH_TIMEOUT(!dialog.message().isEmpty(), kShortMs);
  qInfo("message: %s", qPrintable(dialog.message()));
  QVERIFY(dialog.message().contains(QStringLiteral("720×480 px")));
  QVERIFY(dialog.message().contains(QStringLiteral("160×120 px")));
  QVERIFY(dialog.message().contains(QStringLiteral("small_rig.yaml")));
  QVERIFY(!dialog.can_connect());
}

void ConnectCamerasDialogTest::ConnectRemembersTheSpecs() {
  LiveConnection asked;
  {
    ConnectCamerasDialog dialog;
    dialog.SetConnection(cameras_);
    QSignalSpy requested(&dialog, &ConnectCamerasDialog::ConnectRequested);
    for (QPushButton* b : dialog.findChildren<QPushButton*>()) {
      if (b->text() == QStringLiteral("Connect")) b->click();
    }
    QCOMPARE(requested.count(), 1);
    asked = requested[0][0].value<LiveConnection>();
  }
  QCOMPARE(asked.left, cameras_.left);
  QCOMPARE(asked.rig_path, cameras_.rig_path);
  const QStringList recent = QSettings().value(settings::kRecentCameraSpecs).toStringList();
  QCOMPARE(recent.value(0), cameras_.left);
  QCOMPARE(recent.value(1), cameras_.right);
  ConnectCamerasDialog again;  // opens with what was connected last
  QCOMPARE(again.connection().left, cameras_.left);
  QCOMPARE(again.connection().right, cameras_.right);
  QCOMPARE(again.connection().rig_path, cameras_.rig_path);
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::ConnectCamerasDialogTest>(argc, argv);
}
#include "connect_cameras_dialog_test.moc"
