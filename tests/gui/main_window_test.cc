// The whole display in a real window on the bundled demo (its first 110 frames): the table
// lists the simulator's ships at their ranges, a click on a ship makes a manual target that
// follows it, palettes, resizing, errors that leave the window usable, and closing while
// playing. Screenshots of each palette go to $LOOKOUT_TEST_OUTPUT; the GUI thread's event-loop
// latency while playing is written there too (measured, not asserted: GUIDE §7).

#include "gui/main_window.h"

#include "core/io/truth_file.h"
#include "gui/event_loop_probe.h"
#include "gui/plan_view.h"
#include "gui/settings.h"
#include "gui/target_selection.h"
#include "gui/target_table.h"
#include "gui/target_table_model.h"
#include "gui/video_view.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "gui_test_support.h"
#include <QAction>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTextStream>

namespace lookout::gui {
namespace {

constexpr int kDemoFrames = 110;
constexpr int kLongMs = 240 * 1000;  // processing 100 frames on a shared, loaded machine
constexpr int kShortMs = 30 * 1000;

double AngleDiffDeg(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

bool Ship(const TruthTarget& t) {
  return t.type != "buoy" && t.type != "pier" &&
         (t.left.state == TruthViewState::kVisible ||
          t.left.state == TruthViewState::kPartlyHullDown);
}

// The target nearest the ship's position, within 5 % of its range plus half its length (the
// tracker measures the edges it sees, the truth is amidships).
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

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void PlaysTheDemoAndListsTheShipsAtTheirRanges();
  void ClickOnAShipMakesAManualTargetThatFollowsIt();
  void SwitchesPalettesAndSavesScreenshots();
  void ResizesAndKeepsDrawing();
  void CorruptRecordingShowsAnErrorAndStaysResponsive();
  void BadCalibrationIsNamedAndTheOpenRecordingStays();
  void CutVideoNamesTheFirstMissingFrameAndStaysResponsive();
  void UndecodableFrameShowsAnErrorAndStaysResponsive();
  void ClosesCleanlyWhilePlaying();
  void RemembersLayoutAndViewSettings();
  void cleanupTestCase() { window_.reset(); }

 private:
  // Steps to `index` one frame at a time (each step processes the frame shown).
  void StepTo(qint64 index);
  void SaveShot(const QString& name);

  std::unique_ptr<MainWindow> window_;
  QString demo_, corrupt_, damaged_;
  std::vector<TruthFrame> truth_;
  QTemporaryDir temp_;
};

void MainWindowTest::initTestCase() {
  QSettings().clear();
  demo_ = testing::DemoRecording(kDemoFrames);
  truth_ = ReadTruthFrames(QDir(demo_).filePath(QStringLiteral("truth.jsonl")).toStdString());
  QCOMPARE(static_cast<int>(truth_.size()), kDemoFrames);
  QVERIFY(temp_.isValid());
  corrupt_ = temp_.filePath(QStringLiteral("corrupt"));
  testing::WriteCorruptRecording(corrupt_);
  damaged_ = temp_.filePath(QStringLiteral("damaged"));
  testing::WriteDamagedRecording(damaged_);

  window_ = std::make_unique<MainWindow>();
  window_->SetErrorDialogsEnabled(false);
  window_->SetFastPlayback(true);  // every frame processed: the tracker sees them all
  window_->resize(1600, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void MainWindowTest::SaveShot(const QString& name) {
  window_->PresentNow();
  QVERIFY(window_->grab().save(QDir(testing::OutputDir()).filePath(name)));
}

void MainWindowTest::StepTo(qint64 index) {
  while (window_->shown_frame()->index < index) {
    const qint64 next = window_->shown_frame()->index + 1;
    window_->Step(1);
    QTRY_VERIFY_WITH_TIMEOUT(window_->shown_frame()->index == next, kShortMs);
  }
}

void MainWindowTest::PlaysTheDemoAndListsTheShipsAtTheirRanges() {
  QSignalSpy opened(window_.get(), &MainWindow::RecordingOpened);
  window_->OpenRecording(demo_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  QCOMPARE(window_->summary().frame_count, qint64{kDemoFrames});
  window_->PauseAfter(99);
  window_->Play();
  QTRY_VERIFY_WITH_TIMEOUT(
      window_->shown_frame() && window_->shown_frame()->index == 99 && !window_->playing(),
      kLongMs);
  window_->PresentNow();
  const std::vector<Target>& listed = window_->target_table()->target_model()->targets();
  // Every target a row, and the AIS stations the cameras do not see (the tanker to starboard, and
  // a ship not yet fused) one each.
  int ais_only = 0;
  for (const TargetRow& row : window_->target_table()->target_model()->rows())
    ais_only += row.source == TargetSource::kAis;
  QCOMPARE(window_->target_table()->model()->rowCount(),
           static_cast<int>(listed.size()) + ais_only);
  QVERIFY(ais_only >= 1);  // SKAGEN SPIRIT, outside the view
  int ships = 0;
  for (const TruthTarget& ship : truth_[99].targets) {
    if (!Ship(ship)) continue;
    ++ships;
    const Target* target = Nearest(listed, ship);
    QVERIFY2(target, qPrintable(QStringLiteral("%1 (range %2 m, bearing %3) is not in the table")
                                    .arg(QString::fromStdString(ship.name))
                                    .arg(ship.range_m, 0, 'f', 0)
                                    .arg(ship.bearing_deg, 0, 'f', 1)));
    if (!target) continue;
    const double error = (target->range_m - ship.range_m) / ship.range_m;
    qInfo("%-15s truth %6.0f m  target %2d %6.0f m  (%+.1f %%)  bearing %5.1f, truth %5.1f",
          ship.name.c_str(), ship.range_m, target->id, target->range_m, 100.0 * error,
          target->bearing_deg, ship.bearing_deg);
    QVERIFY2(std::fabs(error) < 0.05, ship.name.c_str());
  }
  QVERIFY(ships >= 3);  // ferry, container ship, fishing boat
  SaveShot(QStringLiteral("main_window_demo_frame100.png"));
}

void MainWindowTest::ClickOnAShipMakesAManualTargetThatFollowsIt() {
  QVERIFY(window_->shown_frame() && window_->shown_frame()->index == 99);
  // The ferry, at the left edge of its hull in the left image: an edge the template can follow.
  const TruthTarget* ferry = nullptr;
  for (const TruthTarget& t : truth_[99].targets) {
    if (t.name == "ferry") ferry = &t;
  }
  QVERIFY(ferry && ferry->left.box_px);
  const auto& box = *ferry->left.box_px;
  const QPointF pick(box[0] + 0.25 * (box[2] - box[0]), 0.5 * (box[1] + box[3]));
  QSignalSpy acquired(window_.get(), &MainWindow::TargetAcquired);
  VideoView* video = window_->video_view();
  QTest::mouseClick(video, Qt::LeftButton, Qt::ShiftModifier,
                    video->LeftImageToWidget(pick)->toPoint());
  QTRY_COMPARE_WITH_TIMEOUT(acquired.count(), 1, kShortMs);
  const int id = acquired[0][0].toInt();
  QVERIFY2(id > 0, "the pick on the ferry found nothing to follow");
  StepTo(kDemoFrames - 1);
  const std::vector<Target>& listed = window_->target_table()->target_model()->targets();
  const auto it =
      std::find_if(listed.begin(), listed.end(), [id](const Target& t) { return t.id == id; });
  QVERIFY2(it != listed.end(), "the manual target was dropped");
  QCOMPARE(it->origin, TargetOrigin::kManual);
  for (const TruthTarget& t : truth_[kDemoFrames - 1].targets) {
    if (t.name != "ferry") continue;
    const double error = (it->range_m - t.range_m) / t.range_m;
    qInfo("manual target %d on the ferry after 10 frames: %.0f m, truth %.0f m (%+.1f %%)", id,
          it->range_m, t.range_m, 100.0 * error);
    QVERIFY(std::fabs(error) < 0.05);
    QVERIFY(AngleDiffDeg(it->bearing_deg, t.bearing_deg) < 3.0);
  }
  QCOMPARE(window_->selection()->selected_id(), id);  // acquisition selects it
}

void MainWindowTest::SwitchesPalettesAndSavesScreenshots() {
  PlanView* plan = window_->plan_view();
  for (const Palette palette : {Palette::kDay, Palette::kDusk, Palette::kNight}) {
    window_->SetPalette(palette);
    QApplication::processEvents();
    QCOMPARE(CurrentPalette(), palette);
    QCOMPARE(QSettings().value(settings::kPalette).toString(), PaletteName(palette));
    window_->PresentNow();
    const QImage shot = window_->grab().toImage();
    QVERIFY(
        shot.save(QDir(testing::OutputDir())
                      .filePath(QStringLiteral("main_window_%1.png").arg(PaletteName(palette)))));
    // The plan view, rendered in this palette's background, is in the window's grab.
    const QPoint corner = plan->mapTo(window_.get(), QPoint(8, plan->height() - 8));
    const QColor expected = ColorsFor(palette).plan_background;
    const QColor got = shot.pixelColor(corner);
    QVERIFY2(testing::ColorDistance(got, expected) < 12,
             qPrintable(got.name() + QStringLiteral(" instead of ") + expected.name()));
    QCOMPARE(window_->palette().color(QPalette::Window),
             QApplication::palette().color(QPalette::Window));
  }
  window_->SetPalette(Palette::kDay);
}

void MainWindowTest::ResizesAndKeepsDrawing() {
  for (const QSize size : {QSize(1000, 640), QSize(1900, 1000), QSize(1600, 900)}) {
    window_->resize(size);
    QTRY_COMPARE_WITH_TIMEOUT(window_->size(), size, kShortMs);
    QApplication::processEvents();
    window_->PresentNow();
    QVERIFY(window_->plan_view()->width() > 150 && window_->plan_view()->height() > 150);
    QVERIFY(window_->video_view()->rect().contains(
        window_->video_view()->LeftImageToWidget({360, 240})->toPoint()));
    if (size.width() == 1000) SaveShot(QStringLiteral("main_window_small.png"));
  }
}

void MainWindowTest::CorruptRecordingShowsAnErrorAndStaysResponsive() {
  window_->SetErrorDialogsEnabled(true);
  QSignalSpy errors(window_.get(), &MainWindow::ErrorReported);
  window_->OpenRecording(corrupt_);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, kShortMs);
  const QString message = errors[0][0].toString();
  QVERIFY2(message.contains(corrupt_), qPrintable(message));
  QMessageBox* box = nullptr;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (auto* b = qobject_cast<QMessageBox*>(w); b && b->isVisible()) box = b;
  }
  QVERIFY(box);
  QVERIFY(!box->isModal());  // the window stays usable behind it
  // The demo is still open and answers: a step back shows the frame before.
  QCOMPARE(window_->summary().dir, demo_);
  const qint64 before = window_->shown_frame()->index;
  window_->Step(-1);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, before - 1, kShortMs);
  box->close();
  window_->SetErrorDialogsEnabled(false);
}

// Issue 25, fault injection: a recording whose calibration.yaml lost a field.
void MainWindowTest::BadCalibrationIsNamedAndTheOpenRecordingStays() {
  const QString dir = temp_.filePath(QStringLiteral("bad_calibration"));
  testing::WriteSmallRecording(dir, 3);
  std::ofstream(QDir(dir).filePath(QStringLiteral("calibration.yaml")).toStdString())
      << "format_version: 1\ncameras: {left: {width_px: 160}}\n";
  QSignalSpy errors(window_.get(), &MainWindow::ErrorReported);
  window_->OpenRecording(dir);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, kShortMs);
  const QString message = errors[0][0].toString();
  QVERIFY2(message.contains(QStringLiteral("calibration.yaml")) &&
               message.contains(QStringLiteral("cameras.left")),
           qPrintable(message));
  QCOMPARE(window_->summary().dir, demo_);
  const qint64 before = window_->shown_frame()->index;
  window_->Step(1);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, before + 1, kShortMs);
}

// Issue 25, fault injection: a recording whose left video was cut after it was closed (a copy
// that stopped). It opens; the first frame past the cut is named, and the frames before it
// still show.
void MainWindowTest::CutVideoNamesTheFirstMissingFrameAndStaysResponsive() {
  const QString dir = temp_.filePath(QStringLiteral("cut_video"));
  testing::WriteSmallRecording(dir, 12);
  QFile video(QDir(dir).filePath(QStringLiteral("left.mkv")));
  QVERIFY(video.resize(video.size() / 2));
  QSignalSpy opened(window_.get(), &MainWindow::RecordingOpened);
  QSignalSpy errors(window_.get(), &MainWindow::ErrorReported);
  window_->OpenRecording(dir);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  window_->Step(11);
  QTRY_VERIFY_WITH_TIMEOUT(errors.count() >= 1, kShortMs);
  const QString message = errors[0][0].toString();
  QVERIFY2(
      message.contains(QStringLiteral("left.mkv")) && message.contains(QStringLiteral("frame")),
      qPrintable(message));
  window_->Step(-100);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, qint64{0}, kShortMs);
  window_->OpenRecording(demo_);  // as the tests after this one expect
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, kShortMs);
}

void MainWindowTest::UndecodableFrameShowsAnErrorAndStaysResponsive() {
  QSignalSpy opened(window_.get(), &MainWindow::RecordingOpened);
  QSignalSpy errors(window_.get(), &MainWindow::ErrorReported);
  window_->OpenRecording(damaged_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  window_->Play();
  QTRY_VERIFY_WITH_TIMEOUT(errors.count() >= 1, kShortMs);
  QVERIFY2(errors[0][0].toString().contains(QStringLiteral("frame")),
           qPrintable(errors[0][0].toString()));
  QTRY_VERIFY_WITH_TIMEOUT(!window_->playing(), kShortMs);
  window_->PresentNow();
  // Seeking back to the first frame still works.
  window_->Step(-100);
  QTRY_COMPARE_WITH_TIMEOUT(window_->shown_frame()->index, qint64{0}, kShortMs);
}

void MainWindowTest::ClosesCleanlyWhilePlaying() {
  window_.reset();
  auto window = std::make_unique<MainWindow>();
  window->SetErrorDialogsEnabled(false);
  window->resize(1600, 900);
  window->show();
  QVERIFY(QTest::qWaitForWindowExposed(window.get()));
  QSignalSpy opened(window.get(), &MainWindow::RecordingOpened);
  window->OpenRecording(demo_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kShortMs);
  QSignalSpy shown(window.get(), &MainWindow::FrameShown);
  window->Play();  // paced, at the recording's 10 fps
  QTRY_VERIFY_WITH_TIMEOUT(window->playing(), kShortMs);
  // Play for a while and note how late the GUI thread ran (GUIDE §7: reported, not asserted).
  QTest::qWait(6000);
  const EventLoopProbe* probe = window->event_loop_probe();
  const QString figures =
      QStringLiteral(
          "demo 720x480 at 1x, paced: %1 frames shown in 6 s, %2 probe samples; "
          "event-loop lateness p99 %3 ms, max %4 ms; %5 frames dropped\n")
          .arg(shown.count())
          .arg(probe->samples())
          .arg(probe->QuantileMs(0.99), 0, 'f', 1)
          .arg(probe->MaxMs(), 0, 'f', 1)
          .arg(window->shown_frame() ? window->shown_frame()->dropped_frames : 0);
  qInfo("%s", qPrintable(figures));
  QFile file(QDir(testing::OutputDir()).filePath(QStringLiteral("gui_latency.txt")));
  if (file.open(QIODevice::WriteOnly | QIODevice::Text)) QTextStream(&file) << figures;
  QVERIFY(shown.count() > 5);
  QVERIFY(window->playing());

  const auto start = std::chrono::steady_clock::now();
  QVERIFY(window->close());
  window.reset();  // joins both worker threads
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  qInfo("closed while playing in %.0f ms", ms);
  QVERIFY(ms < kShortMs);
}

void MainWindowTest::RemembersLayoutAndViewSettings() {
  {
    MainWindow first;
    first.resize(1200, 700);
    first.show();
    QVERIFY(QTest::qWaitForWindowExposed(&first));
    first.RestoreLayout();
    // The officer's choices, through the plan view and the menus' actions.
    first.plan_view()->SetRangeNm(0.5);  // emits RangeChanged: stored like a wheel turn
    for (QAction* action : first.findChildren<QAction*>()) {
      if (action->text() == QStringLiteral("&Salient points")) action->setChecked(true);
      if (action->text() == QStringLiteral("&Right camera")) action->trigger();
    }
    first.SetPalette(Palette::kDusk);
    first.resize(1300, 760);
    QTRY_COMPARE_WITH_TIMEOUT(first.size(), QSize(1300, 760), kShortMs);
    first.SaveLayout();
  }
  MainWindow second;
  second.RestoreLayout();
  second.show();
  QVERIFY(QTest::qWaitForWindowExposed(&second));
  QCOMPARE(second.size(), QSize(1300, 760));
  QCOMPARE(second.plan_view()->range_nm(), 0.5);
  QVERIFY(second.video_view()->overlays().salient);
  QCOMPARE(second.video_view()->video_layout(), VideoLayout::kRight);
  QCOMPARE(QSettings().value(settings::kPalette).toString(), QStringLiteral("dusk"));
  ApplyPalette(Palette::kDay);
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::MainWindowTest>(argc, argv);
}
#include "main_window_test.moc"
