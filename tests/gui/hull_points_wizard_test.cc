// The hull points wizard walked through with QTest over a simulated recording with hull
// markers (resources/scenarios/hull_markers.yaml): each marker clicked 1 px off its true pixel
// in frame 0, its template checked, the rotation of each camera tracked over the recording and
// compared with the truth's φ (vibration included), the rig saved with its templates and read
// back by HullPointTracker.

#include "gui/calibration/hull_points_wizard.h"

#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/hull_markers.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/hull_click_page.h"
#include "gui/calibration/hull_track_page.h"
#include "gui/calibration/line_plot.h"
#include "gui/main_window.h"

#include <cmath>
#include <fstream>
#include <memory>

#include "gui_test_support.h"
#include <QAbstractButton>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

namespace lookout::gui {
namespace {

constexpr int kTimeoutMs = 120 * 1000;
constexpr int kFrames = 8;

// The hull-marker scenario's first frames, rendered once into the output folder.
QString HullRecording() {
  const QString dir =
      QDir(testing::OutputDir()).filePath(QStringLiteral("hull-markers-%1").arg(kFrames));
  if (QFileInfo::exists(QDir(dir).filePath(QString::fromLatin1(recording_files::kInfo))))
    return dir;
  const QString partial = dir + QStringLiteral(".partial");
  QDir(partial).removeRecursively();
  SimulateOptions options;
  options.max_frames = kFrames;
  SimulateRecording(LoadScenario(ResourcePath("scenarios/hull_markers.yaml")),
                    partial.toStdString(), options);
  QDir(dir).removeRecursively();
  QDir().rename(partial, dir);
  return dir;
}

// Each frame's true φ per camera (vibration included), from truth.jsonl.
std::vector<std::array<Eigen::Vector3d, 2>> TruthPhi(const QString& recording) {
  std::ifstream in(QDir(recording).filePath(QStringLiteral("truth.jsonl")).toStdString());
  std::vector<std::array<Eigen::Vector3d, 2>> phi;
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json frame = nlohmann::json::parse(line);
    std::array<Eigen::Vector3d, 2> both;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const auto& p = frame["cameras"][SideName(side)]["phi_deg"];
      both[static_cast<int>(side)] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    phi.push_back(both);
  }
  return phi;
}

void Shot(QWidget* widget, const QString& name) {
  QTest::qWait(50);
  QVERIFY(widget->grab().save(QDir(testing::OutputDir()).filePath(name)));
}

// A grey image with one 2x2 checker (a corner at `centre`) or a fine repeated pattern.

}  // namespace

class HullPointsWizardTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void ClickedMarkersTrackTheTrueRotationAndSave();

 private:
  QString recording_;
  QTemporaryDir temp_;
};

void HullPointsWizardTest::initTestCase() {
  QSettings().clear();
  QVERIFY(temp_.isValid());
  recording_ = HullRecording();
}

void HullPointsWizardTest::ClickedMarkersTrackTheTrueRotationAndSave() {
  const StereoRig truth =
      LoadRig(QDir(recording_).filePath(QStringLiteral("calibration.yaml")).toStdString());
  QVERIFY(truth.hull_points.size() >= 2);
  StereoRig plain = truth;
  plain.hull_points.clear();
  const QString plain_path = temp_.filePath(QStringLiteral("rig.yaml"));
  SaveRig(plain, plain_path.toStdString());

  HullPointsWizard wizard;
  wizard.resize(1400, 900);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  wizard.source_page()->SetRecording(recording_, 0);
  wizard.source_page()->SetRig(plain_path);
  wizard.source_page()->SetTemplateHalfPx(7);
  Shot(&wizard, QStringLiteral("hull_wizard_1_source.png"));
  wizard.next();
  QVERIFY2(wizard.currentId() == HullPointsWizard::kClickLeft,
           qPrintable(wizard.source_page()->message()));

  for (Side side : {Side::kLeft, Side::kRight}) {
    HullClickPage* page = wizard.click_page(side);
    QCOMPARE(wizard.currentPage(), page);
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());  // none clicked yet
    for (const HullPoint& p : truth.hull_points) {
      const HullPoint::View& view = side == Side::kLeft ? p.left : p.right;
      if (side == Side::kLeft) page->AddPoint(QString::fromStdString(p.name), p.position_ship_m);
      if (!view.seen) continue;
      QVERIFY(page->SelectPoint(QString::fromStdString(p.name)));
      page->image_view()->ClickImagePixel(QPointF(view.pixel.x() + 1.0, view.pixel.y() + 1.0));
    }
    const int s = static_cast<int>(side);
    for (const HullPointDraft& d : wizard.state().points) {
      if (!d.pixel[s]) continue;
      QVERIFY2(d.check[s].distinct, d.check[s].reason.c_str());
    }
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled() || side == Side::kRight);
    Shot(&wizard, QStringLiteral("hull_wizard_2_points_%1.png").arg(SideName(side)));
    wizard.next();
  }

  HullTrackPage* track = wizard.track_page();
  QCOMPARE(wizard.currentPage(), track);
  QTRY_VERIFY_WITH_TIMEOUT(!track->busy() && !track->rotations().empty(), kTimeoutMs);
  const auto truth_phi = TruthPhi(recording_);
  QCOMPARE(static_cast<int>(track->rotations().size()), kFrames);
  double worst_deg = 0.0, worst_yaw_deg = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    for (int s = 0; s < 2; ++s) {
      const CameraRotation& r = track->rotations()[i][s];
      QVERIFY2(r.measured, qPrintable(QStringLiteral("frame %1 camera %2").arg(i).arg(s)));
      const Eigen::Vector3d error = r.phi_deg - truth_phi[i][s];
      worst_deg = std::max(worst_deg, error.cwiseAbs().maxCoeff());
      worst_yaw_deg = std::max(worst_yaw_deg, std::abs(error.y()));
    }
  }
  qInfo("tracked phi vs truth over %d frames: worst %.4f deg, worst yaw %.4f deg", kFrames,
        worst_deg, worst_yaw_deg);
  QVERIFY(worst_yaw_deg < 0.01);
  QVERIFY(worst_deg < 0.03);
  QCOMPARE(static_cast<int>(track->plot()->series().size()), 4);  // φx and φy of each camera
  QCOMPARE(static_cast<int>(track->plot()->series()[1].points.size()), kFrames);
  const QString saved = temp_.filePath(QStringLiteral("rig_hull.yaml"));
  QVERIFY2(track->SaveTo(saved), qPrintable(track->message()));
  Shot(&wizard, QStringLiteral("hull_wizard_3_tracking.png"));

  const StereoRig back = LoadRig(saved.toStdString());
  QCOMPARE(back.hull_points.size(), truth.hull_points.size());
  for (size_t k = 0; k < back.hull_points.size(); ++k) {
    const HullPoint& p = back.hull_points[k];
    QCOMPARE(p.left.seen, truth.hull_points[k].left.seen);
    if (p.left.seen) {
      QCOMPARE(QString::fromStdString(p.left.template_file),
               QString::fromStdString(HullTemplateFileName(p.name, Side::kLeft)));
      QVERIFY(QFileInfo::exists(temp_.filePath(QString::fromStdString(p.left.template_file))));
    }
  }
  // What the pipeline will do with it: the tracker reads the templates beside the file.
  HullPointTracker tracker(back, temp_.path().toStdString());
  QVERIFY(tracker.enabled());

  // Apply: the main window opens the recording again with the new rig, and its processing
  // measures each camera's rotation from the hull points.
  MainWindow window;
  window.SetErrorDialogsEnabled(false);
  window.SetFastPlayback(true);
  window.show();
  QSignalSpy opened(&window, &MainWindow::RecordingOpened);
  window.OpenRecording(recording_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kTimeoutMs);
  QSignalSpy shown(&window, &MainWindow::FrameShown);
  // First the rig without hull points (so the recording's own, which has them, is not used)...
  window.ApplyRig(plain_path);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, kTimeoutMs);
  shown.clear();  // frames of the recording opened before
  window.Step(1);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, kTimeoutMs);
  QVERIFY2(window.last_error().isEmpty(), qPrintable(window.last_error()));
  QVERIFY(window.shown_frame() && window.shown_frame()->result);
  QVERIFY(!window.shown_frame()->result->motion.cameras[0].measured);
  // ... then the wizard's.
  connect(&wizard, &HullPointsWizard::RigApplied, &window, &MainWindow::ApplyRig);
  for (QPushButton* button : track->findChildren<QPushButton*>()) {
    if (button->text().startsWith(QStringLiteral("Apply"))) button->click();
  }
  QCOMPARE(window.applied_rig(), saved);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 3, kTimeoutMs);
  shown.clear();  // frames with the plain rig
  window.Step(1);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, kTimeoutMs);
  QVERIFY2(window.last_error().isEmpty(), qPrintable(window.last_error()));
  const DisplayFrame* frame = window.shown_frame();
  QVERIFY(frame && frame->result);
  QVERIFY(frame->result->motion.cameras[0].measured);
  QVERIFY(frame->result->motion.cameras[1].measured);
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::HullPointsWizardTest>(argc, argv);
}
#include "hull_points_wizard_test.moc"
