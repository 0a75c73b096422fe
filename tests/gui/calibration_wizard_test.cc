// The calibration wizards walked through with QTest over a simulated calibration session
// (core/sim/calibration_session.h): board images per camera, the harbour's surveyed landmarks
// clicked 1 px off their true pixel so that RefineCorner has to find them, the rig saved, and
// the saved rig compared with the session's rig_truth.yaml. Screenshots of each page go to the
// test output folder.

#include "core/calib/surveyed_points.h"
#include "core/geometry/rig_io.h"
#include "core/pipeline/frame_analyzer.h"
#include "core/sim/calibration_session.h"
#include "gui/calibration/camera_pair_wizard.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/hull_points_wizard.h"
#include "gui/calibration/intrinsics_page.h"
#include "gui/calibration/points_page.h"
#include "gui/calibration/rig_result_page.h"
#include "gui/calibration/source_page.h"
#include "gui/main_window.h"
#include "gui/palette.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "gui_test_support.h"
#include <QAbstractButton>
#include <QAction>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

namespace lookout::gui {
namespace {

constexpr int kTimeoutMs = 120 * 1000;
// The session's default. With 8 the principal point came out up to 0.7 px off, 0.045° of yaw
// (the pose is found with the board's K): u0 is yaw, v0 is pitch.
constexpr int kBoardViews = 15;
constexpr int kLandmarks = 20;

// The dissertation's rig in harbour, rendered once into the output folder and reused.
QString Session() {
  const QString dir = QDir(testing::OutputDir()).filePath(QStringLiteral("calibration-session"));
  if (QFileInfo::exists(QDir(dir).filePath(QStringLiteral("rig_truth.yaml")))) return dir;
  CalibrationSessionSpec spec;
  spec.views = kBoardViews;
  spec.landmarks = kLandmarks;
  const QString partial = dir + QStringLiteral(".partial");
  QDir(partial).removeRecursively();
  RenderCalibrationSession(
      LoadScenario(ResourcePath("scenarios/calibration/dissertation_rig.yaml")), spec,
      partial.toStdString());
  QDir(dir).removeRecursively();
  QDir().rename(partial, dir);
  return dir;
}

QString SessionFile(const QString& session, const char* name) {
  return QDir(session).filePath(QString::fromLatin1(name));
}

// Largest angle (degrees) between the two cameras' rays through the same pixel, over a grid
// across the image: what a calibration error does to a measured bearing, whichever of K and φ
// carries it (a shift of u0 and a turn in yaw look alike on distant points).
double WorstPointingErrorDeg(const RigCamera& a, const RigCamera& b) {
  const Camera ca = a.InShip(), cb = b.InShip();
  double worst = 0.0;
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 6; ++j) {
      const Eigen::Vector2d px(i * (a.intrinsics.width_px - 1) / 8.0,
                               j * (a.intrinsics.height_px - 1) / 6.0);
      const double cos_angle = std::clamp(ca.Unproject(px).dot(cb.Unproject(px)), -1.0, 1.0);
      worst = std::max(worst, std::acos(cos_angle) * 180.0 / M_PI);
    }
  }
  return worst;
}

void Shot(QWidget* widget, const QString& name) {
  QTest::qWait(50);  // let queued repaints through
  QVERIFY(widget->grab().save(QDir(testing::OutputDir()).filePath(name)));
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void CameraPairFromBoardAndClickedLandmarksMatchesTheTruth();
  void CameraPairFromPointFilesWithoutABoard();
  void MagnifierAndClickMapToTheImagePixel();
  void RecordingWithoutABoardSaysSo();
  void ToolsMenuOpensTheWizardAndApplyReachesTheWindow();

 private:
  QString session_;
  StereoRig truth_;
};

void CalibrationWizardTest::initTestCase() {
  QSettings().clear();
  session_ = Session();
  truth_ = LoadRig(SessionFile(session_, "rig_truth.yaml").toStdString());
}

void CalibrationWizardTest::CameraPairFromBoardAndClickedLandmarksMatchesTheTruth() {
  CameraPairWizard wizard;
  wizard.resize(1400, 900);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  const QString board = SessionFile(session_, "board");
  wizard.source_page()->SetImageFolders(board, board);
  wizard.source_page()->SetLandmarkImages(SessionFile(session_, "landmarks/left.png"),
                                          SessionFile(session_, "landmarks/right.png"));
  BoardSpec spec;
  spec.cols = 9;
  spec.rows = 6;
  spec.square_m = 0.09;
  wizard.source_page()->SetBoard(spec);
  Shot(&wizard, QStringLiteral("calibration_wizard_1_source.png"));
  wizard.next();

  for (Side side : {Side::kLeft, Side::kRight}) {
    IntrinsicsPage* page = wizard.intrinsics_page(side);
    QCOMPARE(wizard.currentPage(), page);
    QTRY_VERIFY_WITH_TIMEOUT(!page->busy() && page->calibration().has_value(), kTimeoutMs);
    const BoardCalibration& b = *page->calibration();
    QCOMPARE(static_cast<int>(b.views.size()), kBoardViews);
    QVERIFY2(b.rms_px < 0.3, qPrintable(QString::number(b.rms_px)));
    const Intrinsics& k = truth_.camera(side).intrinsics;
    QVERIFY2(std::abs(b.intrinsics.alpha_u / k.alpha_u - 1.0) < 0.01,
             qPrintable(QStringLiteral("fx %1 vs %2").arg(b.intrinsics.alpha_u).arg(k.alpha_u)));
    QCOMPARE(page->view_list()->count(), kBoardViews);
    QVERIFY(!page->image_view()->marks().empty());  // the selected view's corners
    if (side == Side::kLeft) {
      // A view unticked is left out by "Calibrate again", and comes back when ticked.
      const int used = b.views_used;
      page->view_list()->item(0)->setCheckState(Qt::Unchecked);
      page->Recalibrate();
      QTRY_VERIFY_WITH_TIMEOUT(!page->busy() && page->calibration().has_value(), kTimeoutMs);
      QCOMPARE(page->calibration()->views_used, used - 1);
      QVERIFY(!page->calibration()->views[0].found);
      page->view_list()->item(0)->setCheckState(Qt::Checked);
      page->Recalibrate();
      QTRY_VERIFY_WITH_TIMEOUT(!page->busy() && page->calibration().has_value(), kTimeoutMs);
      QCOMPARE(page->calibration()->views_used, used);
    }
    Shot(&wizard, QStringLiteral("calibration_wizard_2_intrinsics_%1.png").arg(SideName(side)));
    wizard.next();
  }

  double worst_click_error_px = 0.0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    PointsPage* page = wizard.points_page(side);
    QCOMPARE(wizard.currentPage(), page);
    if (side == Side::kLeft) {
      QVERIFY2(page->LoadSurvey(SessionFile(session_, "landmarks/survey.csv")),
               qPrintable(page->message()));
    }
    QVERIFY(page->table()->rowCount() > 0);  // the right page takes the left's survey
    const std::vector<SurveyedPoint> truth =
        LoadSurveyedPoints(SessionFile(session_, side == Side::kLeft ? "landmarks/points_left.csv"
                                                                     : "landmarks/points_right.csv")
                               .toStdString());
    for (const SurveyedPoint& p : truth) {
      QVERIFY(page->SelectPoint(QString::fromStdString(p.name)));
      // 1 px off along both axes: the corner refinement has to bring it back.
      page->image_view()->ClickImagePixel(QPointF(p.pixel.x() + 1.0, p.pixel.y() + 1.0));
    }
    const std::vector<SurveyedPoint> placed = page->PlacedPoints();
    QCOMPARE(placed.size(), truth.size());
    for (size_t i = 0; i < placed.size(); ++i) {
      worst_click_error_px =
          std::max(worst_click_error_px, (placed[i].pixel - truth[i].pixel).norm());
    }
    QVERIFY2(page->calibration().has_value(), qPrintable(page->message()));
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
    // Every placed point shows its residual.
    for (int r = 0; r < page->table()->rowCount(); ++r) {
      if (!page->table()->item(r, 4)->text().isEmpty())
        QVERIFY(!page->table()->item(r, PointsPage::kColumnResidual)->text().isEmpty());
    }
    Shot(&wizard, QStringLiteral("calibration_wizard_3_points_%1.png").arg(SideName(side)));
    wizard.next();
  }
  qInfo("worst refined click: %.3f px from the true corner", worst_click_error_px);
  QVERIFY2(worst_click_error_px < 0.25, qPrintable(QString::number(worst_click_error_px)));

  RigResultPage* result = wizard.result_page();
  QCOMPARE(wizard.currentPage(), result);
  QVERIFY(result->rig().has_value());
  const QString path = QDir(testing::OutputDir()).filePath(QStringLiteral("wizard_rig.yaml"));
  QVERIFY2(result->SaveTo(path), qPrintable(result->message()));
  Shot(&wizard, QStringLiteral("calibration_wizard_4_result.png"));
  // The table's 1 and 2 NM rows agree with ReportRig's own figures.
  const RigCalibrationReport& report = *result->report();
  for (const auto& at : {report.at_1nm, report.at_2nm}) {
    const auto mine = RangeErrorAt(report, at.range_m);
    QVERIFY2(std::abs(mine.total_m - at.total_m) <= 0.05 * at.total_m + 0.1,
             qPrintable(QStringLiteral("%1 vs %2 m").arg(mine.total_m).arg(at.total_m)));
  }

  const StereoRig saved = LoadRig(path.toStdString());
  QVERIFY2(std::abs(saved.BaselineM() - truth_.BaselineM()) < 0.1,
           qPrintable(QString::number(saved.BaselineM())));
  for (Side side : {Side::kLeft, Side::kRight}) {
    const RigCamera& got = saved.camera(side);
    const RigCamera& want = truth_.camera(side);
    const Eigen::Vector3d phi_error = got.phi_deg - want.phi_deg;
    const double position_error = (got.position_ship_m - want.position_ship_m).norm();
    const double fx_error = got.intrinsics.alpha_u / want.intrinsics.alpha_u - 1.0;
    const double pointing_deg = WorstPointingErrorDeg(got, want);
    qInfo(
        "%s: phi error %.4f %.4f %.4f deg, position error %.3f m, fx error %.3f %%, "
        "u0 error %.2f px, worst pointing error %.4f deg",
        SideName(side), phi_error.x(), phi_error.y(), phi_error.z(), position_error,
        100.0 * fx_error, got.intrinsics.u0 - want.intrinsics.u0, pointing_deg);
    // What biases the range is where each pixel's ray points (Eq. 4-3): within 0.02°, about
    // 0.3 px. Yaw alone is looser, since the pose refinement may trade it against u0
    // (PoseOptions::refine_intrinsics): 0.5 px of u0 is 0.03° of yaw.
    QVERIFY2(pointing_deg < 0.02, "pointing");
    QVERIFY2(std::abs(phi_error.y()) < 0.05, "yaw");
    QVERIFY2(std::abs(phi_error.x()) < 0.05 && std::abs(phi_error.z()) < 0.05, "pitch, roll");
    QVERIFY2(position_error < 0.3, "position");
    QVERIFY2(std::abs(fx_error) < 0.01, "fx");
  }
}

void CalibrationWizardTest::CameraPairFromPointFilesWithoutABoard() {
  CameraPairWizard wizard;
  wizard.resize(1400, 900);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  wizard.source_page()->SetUseBoard(false);
  wizard.source_page()->SetLandmarkImages(SessionFile(session_, "landmarks/left.png"),
                                          SessionFile(session_, "landmarks/right.png"));
  wizard.next();
  for (Side side : {Side::kLeft, Side::kRight}) {
    PointsPage* page = wizard.points_page(side);
    QCOMPARE(wizard.currentPage(), page);  // the intrinsics pages are skipped
    const QString points_csv = SessionFile(
        session_, side == Side::kLeft ? "landmarks/points_left.csv" : "landmarks/points_right.csv");
    if (side == Side::kLeft) {
      // Pixels measured elsewhere: straight from the file.
      QVERIFY2(page->LoadPoints(points_csv), qPrintable(page->message()));
    } else {
      // Clicked 1 px off, K and the lens from the points alone (DLT, Eq. 2-31 to 2-37).
      QVERIFY(page->table()->rowCount() > 0);  // the survey the left page's file gave ...
      // ... lacks what only the right camera sees: the whole survey then.
      QVERIFY(page->LoadSurvey(SessionFile(session_, "landmarks/survey.csv")));
      for (const SurveyedPoint& p : LoadSurveyedPoints(points_csv.toStdString())) {
        QVERIFY(page->SelectPoint(QString::fromStdString(p.name)));
        page->image_view()->ClickImagePixel(QPointF(p.pixel.x() + 1.0, p.pixel.y() + 1.0));
      }
    }
    QVERIFY2(page->calibration().has_value(), qPrintable(page->message()));
    const CameraCalibration& c = *page->calibration();
    const RigCamera& want = truth_.camera(side);
    const Eigen::Vector3d phi_error = c.camera.phi_deg - want.phi_deg;
    const double fx_error = c.camera.intrinsics.alpha_u / want.intrinsics.alpha_u - 1.0;
    const double position_error = (c.camera.position_ship_m - want.position_ship_m).norm();
    const double pointing_deg = WorstPointingErrorDeg(c.camera, want);
    qInfo(
        "%s from points alone: rms %.3f px, phi error %.4f %.4f %.4f deg, position error "
        "%.3f m, fx error %.3f %%, worst pointing error %.4f deg",
        SideName(side), c.rms_px, phi_error.x(), phi_error.y(), phi_error.z(), position_error,
        100.0 * fx_error, pointing_deg);
    QVERIFY(c.rms_px < 0.3);
    // The lens is estimated from the points alone, and none lies in the image's corners, where
    // the worst pointing is found: a looser bound than with a board.
    QVERIFY(pointing_deg < 0.03);
    QVERIFY(std::abs(phi_error.y()) < 0.02);
    QVERIFY(std::abs(phi_error.x()) < 0.1 && std::abs(phi_error.z()) < 0.05);
    QVERIFY(position_error < 0.3);
    QVERIFY(std::abs(fx_error) < 0.01);
    if (side == Side::kRight) {
      page->image_view()->ShowMagnifierAt(QPointF(360.0, 240.0));
      Shot(&wizard, QStringLiteral("calibration_wizard_3_points_no_board.png"));
    }
    wizard.next();
  }
  QVERIFY(wizard.result_page()->rig().has_value());
}

// A recording as the source: its frames are read on the worker; none shows the board, so the
// page says why and cannot be left.
void CalibrationWizardTest::RecordingWithoutABoardSaysSo() {
  QTemporaryDir temp;
  const QString recording = temp.filePath(QStringLiteral("small"));
  testing::WriteSmallRecording(recording, 12);
  CameraPairWizard wizard(recording);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  wizard.next();
  IntrinsicsPage* page = wizard.intrinsics_page(Side::kLeft);
  QCOMPARE(wizard.currentPage(), page);
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kTimeoutMs);
  QCOMPARE(page->view_list()->count(), 2);  // frames 0 and 10: every 10th
  QVERIFY(!page->calibration().has_value());
  QVERIFY(!page->isComplete());
  QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
  QLabel* status = page->findChild<QLabel*>(QStringLiteral("status"));
  QVERIFY2(!status->text().isEmpty(), "the page says why");
  qInfo("%s", qPrintable(status->text()));
}

void CalibrationWizardTest::MagnifierAndClickMapToTheImagePixel() {
  ClickImageView view;
  view.resize(800, 600);
  QImage image(720, 480, QImage::Format_RGB32);
  image.fill(Qt::gray);
  view.SetImage(image);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  QSignalSpy clicked(&view, &ClickImageView::ImageClicked);
  const QPointF target(300.0, 200.0);
  const QPointF at = view.ImageToWidget(target);
  QTest::mouseMove(&view, at.toPoint());
  QTRY_VERIFY(view.magnifier_at().has_value());
  QVERIFY((*view.magnifier_at() - target).manhattanLength() < 2.0);
  QTest::mouseClick(&view, Qt::LeftButton, {}, at.toPoint());
  QCOMPARE(clicked.count(), 1);
  const QPointF got = clicked[0][0].toPointF();
  // One widget pixel is 720/800 image px here: the click lands within it.
  QVERIFY2((got - target).manhattanLength() < 2.0,
           qPrintable(QStringLiteral("%1, %2").arg(got.x()).arg(got.y())));
  QVERIFY(!view.WidgetToImage(QPointF(-5, -5)).has_value());
}

void CalibrationWizardTest::ToolsMenuOpensTheWizardAndApplyReachesTheWindow() {
  MainWindow window([](const RecordingReader&) { return std::unique_ptr<FrameAnalyzer>(); });
  window.SetErrorDialogsEnabled(false);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  auto* hull_action = window.findChild<QAction*>(QStringLiteral("hull_points_action"));
  QVERIFY(hull_action);
  hull_action->trigger();
  HullPointsWizard* hull = window.findChild<HullPointsWizard*>();
  QVERIFY(hull);
  QTRY_VERIFY(hull->isVisible());
  hull->close();  // deletes itself
  QTRY_VERIFY(!window.findChild<HullPointsWizard*>());
  auto* action = window.findChild<QAction*>(QStringLiteral("calibrate_pair_action"));
  QVERIFY(action);
  action->trigger();
  CameraPairWizard* wizard = window.findChild<CameraPairWizard*>();
  QVERIFY(wizard);
  QTRY_VERIFY(wizard->isVisible());
  // Night palette: the wizard draws from the application palette.
  ApplyPalette(Palette::kNight);
  wizard->source_page()->SetUseBoard(false);
  wizard->source_page()->SetLandmarkImages(SessionFile(session_, "landmarks/left.png"),
                                           SessionFile(session_, "landmarks/right.png"));
  wizard->next();
  for (Side side : {Side::kLeft, Side::kRight}) {
    QVERIFY(wizard->points_page(side)->LoadPoints(
        SessionFile(session_, side == Side::kLeft ? "landmarks/points_left.csv"
                                                  : "landmarks/points_right.csv")));
    if (side == Side::kLeft) Shot(wizard, QStringLiteral("calibration_wizard_points_night.png"));
    wizard->next();
  }
  const QString path =
      QDir(testing::OutputDir()).filePath(QStringLiteral("wizard_rig_applied.yaml"));
  QVERIFY(wizard->result_page()->SaveTo(path));
  Shot(wizard, QStringLiteral("calibration_wizard_result_night.png"));
  const QColor window_color = wizard->palette().color(QPalette::Window);
  QVERIFY(window_color.lightness() < 40);
  ApplyPalette(Palette::kDay);
  QSignalSpy applied(wizard, &CameraPairWizard::RigApplied);
  for (QPushButton* button : wizard->result_page()->findChildren<QPushButton*>()) {
    if (button->text().startsWith(QStringLiteral("Apply"))) button->click();
  }
  QCOMPARE(applied.count(), 1);
  QCOMPARE(window.applied_rig(), path);

  // A recording opened now is processed with it; one whose images are another size is refused
  // with a message naming both sizes, not processed with a wrong rig.
  QTemporaryDir temp;
  const QString small = temp.filePath(QStringLiteral("small"));
  testing::WriteSmallRecording(small, 4);
  QSignalSpy error(&window, &MainWindow::ErrorReported);
  window.OpenRecording(small);
  QTRY_VERIFY_WITH_TIMEOUT(error.count() > 0, kTimeoutMs);
  QVERIFY2(window.last_error().contains(QStringLiteral("720x480")) &&
               window.last_error().contains(QStringLiteral("160x120")),
           qPrintable(window.last_error()));
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::CalibrationWizardTest>(argc, argv);
}
#include "calibration_wizard_test.moc"
