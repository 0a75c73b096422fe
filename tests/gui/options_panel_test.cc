// The Options panel in a real main window: it lists the tracker's and own-ship motion's keys
// with their tables' ranges, refuses an out-of-range value naming the key, its applied options
// reach the processing of the open recording and of one opened later (a stand-in analyzer
// reports what it ran with), and options files round-trip through Save and Load.

#include "gui/options_panel.h"

#include "core/pipeline/frame_analyzer.h"
#include "core/pipeline/options_io.h"
#include "gui/main_window.h"
#include "gui/plan_view.h"

#include <atomic>
#include <memory>

#include "gui_test_support.h"
#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>

namespace lookout::gui {
namespace {

constexpr int kTimeoutMs = 30 * 1000;

// What the stand-in analyzers saw, written on their worker threads.
struct Seen {
  std::atomic<int> analyzers{0};
  std::atomic<int> frames{0};
  std::atomic<int> confirm_hits{-1};        // of the newest frame
  std::atomic<int> first_confirm_hits{-1};  // of the newest analyzer's first frame
};

class StandIn : public FrameAnalyzer {
 public:
  explicit StandIn(std::shared_ptr<Seen> seen) : seen_(std::move(seen)) { ++seen_->analyzers; }
  FrameResult Analyze(const StereoFrame& frame) override {
    const std::shared_ptr<const PipelineOptions> options = this->options();
    const int hits = options ? options->tracking.confirm_hits : 0;
    if (first_) seen_->first_confirm_hits = hits;
    first_ = false;
    seen_->confirm_hits = hits;
    ++seen_->frames;
    FrameResult result;
    result.frame_index = frame.index;
    return result;
  }

 private:
  std::shared_ptr<Seen> seen_;
  bool first_ = true;
};

template <typename O>
void CheckListed(OptionsPanel* panel, const ParameterTable<O>& table, const QString& section) {
  for (const auto& e : table.entries()) {
    const QString name = QString::fromStdString(e.info.key);
    const QString key = section.isEmpty() ? name : section + QLatin1Char('.') + name;
    QWidget* editor = panel->editor(key);
    QVERIFY2(editor, qPrintable(key));
    QVERIFY2(editor->toolTip().contains(QString::fromStdString(e.info.description)),
             qPrintable(key));
    const QString unit = QString::fromStdString(e.info.unit);
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(editor)) {
      QCOMPARE(e.info.kind, ParameterKind::kDouble);
      QCOMPARE(spin->minimum(), e.info.min);
      QCOMPARE(spin->maximum(), e.info.max);
      QVERIFY2(unit.isEmpty() || spin->suffix().trimmed() == unit, qPrintable(key));
    } else if (auto* ispin = qobject_cast<QSpinBox*>(editor)) {
      QCOMPARE(e.info.kind, ParameterKind::kInt);
      QCOMPARE(static_cast<double>(ispin->minimum()), e.info.min);
      QCOMPARE(static_cast<double>(ispin->maximum()), e.info.max);
    } else {
      QVERIFY2(e.info.kind == ParameterKind::kBool || e.info.kind == ParameterKind::kChoice,
               qPrintable(key));
    }
  }
}

}  // namespace

class OptionsPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void ListsTheTablesKeysWithTheirRanges();
  void RefusesAnOutOfRangeValueNamingTheKey();
  void AppliedOptionsReachTheAnalyzer();
  void SaveThenLoadRoundTrips();
  void LoadErrorNamesTheFileAndKey();
  void RemembersThatThePanelIsOpen();
  void cleanupTestCase() { window_.reset(); }

 private:
  OptionsPanel* panel() const { return window_->options_panel(); }
  QSpinBox* ConfirmHits() const {
    return qobject_cast<QSpinBox*>(panel()->editor(QStringLiteral("tracking.confirm_hits")));
  }

  std::shared_ptr<Seen> seen_ = std::make_shared<Seen>();
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir temp_;
  QString recording_;
};

void OptionsPanelTest::initTestCase() {
  QSettings().clear();
  QVERIFY(temp_.isValid());
  recording_ = temp_.filePath(QStringLiteral("small"));
  testing::WriteSmallRecording(recording_, 12);
  auto seen = seen_;
  window_ = std::make_unique<MainWindow>(
      [seen](const RecordingReader&) { return std::make_unique<StandIn>(seen); });
  window_->SetErrorDialogsEnabled(false);
  window_->SetFastPlayback(true);
  window_->resize(1600, 900);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("options_dock"));
  QVERIFY(dock);
  QVERIFY(dock->isHidden());
  // View ▸ Options shows it.
  QAction* toggle = nullptr;
  for (QAction* action : window_->findChildren<QAction*>()) {
    if (action == dock->toggleViewAction()) toggle = action;
  }
  QVERIFY(toggle);
  toggle->trigger();
  QTRY_VERIFY(dock->isVisible());
}

void OptionsPanelTest::ListsTheTablesKeysWithTheirRanges() {
  CheckListed(panel(), MeasurementParameters(), QString());
  CheckListed(panel(), TrackerParameters(), QStringLiteral("tracking"));
  CheckListed(panel(), MotionParameters(), QStringLiteral("motion"));
  CheckListed(panel(), AlertParameters(), QStringLiteral("alerts"));
  CheckListed(panel(), FusionParameters(), QStringLiteral("fusion"));
  QCOMPARE(
      panel()->keys().size(),
      static_cast<int>(MeasurementParameters().entries().size() +
                       TrackerParameters().entries().size() + MotionParameters().entries().size() +
                       AlertParameters().entries().size() + FusionParameters().entries().size()));
  QVERIFY(panel()->keys().contains(QStringLiteral("alerts.cpa_limit_m")));
  QVERIFY(panel()->keys().contains(QStringLiteral("alerts.silence_s")));
  QVERIFY(panel()->keys().contains(QStringLiteral("match.window_px")));
  QVERIFY(panel()->keys().contains(
      QStringLiteral("motion.hull.") +
      QString::fromStdString(HullPointParameters().entries()[0].info.key)));
  QCOMPARE(ConfirmHits()->value(), TrackerOptions{}.confirm_hits);
}

void OptionsPanelTest::RefusesAnOutOfRangeValueNamingTheKey() {
  const std::shared_ptr<const PipelineOptions> before = panel()->applied();
  QSignalSpy applied(panel(), &OptionsPanel::Applied);
  QSpinBox* spin = ConfirmHits();
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, QStringLiteral("0"));  // the table's range is 1 .. 100
  QVERIFY(!spin->hasAcceptableInput());
  QVERIFY2(panel()->message().contains(QStringLiteral("tracking.confirm_hits")),
           qPrintable(panel()->message()));  // said while typing
  panel()->findChild<QPushButton*>(QStringLiteral("apply"))->click();
  QVERIFY2(panel()->message().contains(QStringLiteral("tracking.confirm_hits must be in [1, 100]")),
           qPrintable(panel()->message()));
  QCOMPARE(applied.count(), 0);
  QCOMPARE(panel()->applied(), before);  // the old options stay
  spin->setValue(TrackerOptions{}.confirm_hits);
  QVERIFY(spin->hasAcceptableInput());
}

void OptionsPanelTest::AppliedOptionsReachTheAnalyzer() {
  QSignalSpy opened(window_.get(), &MainWindow::RecordingOpened);
  window_->OpenRecording(recording_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kTimeoutMs);
  window_->Step(1);
  QTRY_VERIFY_WITH_TIMEOUT(seen_->frames > 0, kTimeoutMs);
  QCOMPARE(seen_->confirm_hits.load(), TrackerOptions{}.confirm_hits);

  ConfirmHits()->setValue(7);
  QVERIFY(panel()->Apply());
  QCOMPARE(panel()->applied()->tracking.confirm_hits, 7);
  // The worker picks them up at its next frame; the GUI did not wait for it.
  window_->Step(1);
  QTRY_COMPARE_WITH_TIMEOUT(seen_->confirm_hits.load(), 7, kTimeoutMs);

  // A recording opened afterwards starts with them.
  const int analyzers = seen_->analyzers;
  seen_->first_confirm_hits = -1;
  window_->OpenRecording(recording_);
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, kTimeoutMs);
  QCOMPARE(seen_->analyzers.load(), analyzers + 1);
  window_->Step(1);
  QTRY_COMPARE_WITH_TIMEOUT(seen_->first_confirm_hits.load(), 7, kTimeoutMs);
}

void OptionsPanelTest::SaveThenLoadRoundTrips() {
  // The measurement keys are edited and saved like the others.
  const QString start = temp_.filePath(QStringLiteral("start.yaml"));
  QFile file(start);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("min_height_m: 3.5\nchannel: gray\ntracking:\n  confirm_hits: 4\n");
  file.close();
  QVERIFY2(panel()->LoadFrom(start), qPrintable(panel()->message()));
  QCOMPARE(ConfirmHits()->value(), 4);

  ConfirmHits()->setValue(5);
  auto* horizon = qobject_cast<QCheckBox*>(panel()->editor(QStringLiteral("motion.horizon")));
  QVERIFY(horizon);
  horizon->setChecked(!MotionOptions{}.horizon);
  auto* residual =
      qobject_cast<QDoubleSpinBox*>(panel()->editor(QStringLiteral("motion.max_residual_px")));
  QVERIFY(residual);
  const double new_residual =
      residual->minimum() + 0.25 * (residual->maximum() - residual->minimum());
  residual->setValue(new_residual);
  auto* window = qobject_cast<QSpinBox*>(panel()->editor(QStringLiteral("match.window_px")));
  QVERIFY(window);
  window->setValue(9);
  // The alerts: section too (options_io.cc parses it).
  auto* cpa_limit =
      qobject_cast<QDoubleSpinBox*>(panel()->editor(QStringLiteral("alerts.cpa_limit_m")));
  QVERIFY(cpa_limit);
  cpa_limit->setValue(300.0);
  auto* guard_zone = qobject_cast<QCheckBox*>(panel()->editor(QStringLiteral("alerts.guard_zone")));
  QVERIFY(guard_zone);
  guard_zone->setChecked(true);
  auto* silence =
      qobject_cast<QDoubleSpinBox*>(panel()->editor(QStringLiteral("alerts.silence_s")));
  QVERIFY(silence);
  silence->setValue(45.0);
  // And the AIS fusion's (fusion:).
  auto* gate = qobject_cast<QDoubleSpinBox*>(panel()->editor(QStringLiteral("fusion.gate_chi2")));
  QVERIFY(gate);
  gate->setValue(20.0);
  const QString saved = temp_.filePath(QStringLiteral("saved.yaml"));
  QVERIFY2(panel()->SaveTo(saved), qPrintable(panel()->message()));

  // The file is one LoadPipelineOptions() reads.
  const PipelineOptions file_options = LoadPipelineOptions(saved.toStdString());
  QCOMPARE(file_options.tracking.confirm_hits, 5);
  QCOMPARE(file_options.motion.horizon, !MotionOptions{}.horizon);
  QCOMPARE(file_options.motion.max_residual_px, residual->value());
  QCOMPARE(file_options.measurement.min_height_m, 3.5);
  QCOMPARE(file_options.measurement.channel, DetectionChannel::kGray);
  QCOMPARE(file_options.measurement.match.window_px, 9);
  QCOMPARE(file_options.alerts.targets.cpa_limit_m, 300.0);
  QCOMPARE(file_options.alerts.targets.guard_zone, true);
  QCOMPARE(file_options.alerts.silence_s, 45.0);
  QCOMPARE(file_options.alerts.targets.tcpa_limit_s, TargetAlertOptions{}.tcpa_limit_s);
  QCOMPARE(file_options.fusion.gate_chi2, 20.0);
  QCOMPARE(file_options.fusion.keep_factor, FusionOptions{}.keep_factor);

  panel()->ResetToDefaults();
  QCOMPARE(ConfirmHits()->value(), TrackerOptions{}.confirm_hits);
  QVERIFY2(panel()->LoadFrom(saved), qPrintable(panel()->message()));
  QCOMPARE(ConfirmHits()->value(), 5);
  QCOMPARE(horizon->isChecked(), !MotionOptions{}.horizon);
  QVERIFY(panel()->Apply());
  QCOMPARE(panel()->applied()->tracking.confirm_hits, 5);
  QCOMPARE(panel()->applied()->motion.max_residual_px, file_options.motion.max_residual_px);
  QCOMPARE(panel()->applied()->measurement.min_height_m, 3.5);
  QCOMPARE(panel()->applied()->alerts.targets.cpa_limit_m, 300.0);
  QCOMPARE(panel()->applied()->alerts.targets.guard_zone, true);
  QCOMPARE(panel()->applied()->fusion.gate_chi2, 20.0);
  // Applied, the guard zone is drawn on the plan.
  QVERIFY(window_->plan_view()->guard_zone().has_value());
  QCOMPARE(window_->plan_view()->guard_zone()->max_range_m, TargetAlertOptions{}.guard_max_range_m);
}

void OptionsPanelTest::LoadErrorNamesTheFileAndKey() {
  const QString bad = temp_.filePath(QStringLiteral("bad.yaml"));
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("tracking:\n  confirm_hits: 0\n");
  file.close();
  const int shown = ConfirmHits()->value();
  QVERIFY(!panel()->LoadFrom(bad));
  QVERIFY2(panel()->message().contains(bad) &&
               panel()->message().contains(QStringLiteral("confirm_hits")),
           qPrintable(panel()->message()));
  QCOMPARE(ConfirmHits()->value(), shown);  // the editors as they were
}

void OptionsPanelTest::RemembersThatThePanelIsOpen() {
  window_->SaveLayout();
  MainWindow second([](const RecordingReader&) { return std::unique_ptr<FrameAnalyzer>(); });
  QVERIFY(second.findChild<QDockWidget*>(QStringLiteral("options_dock"))->isHidden());
  second.RestoreLayout();
  QVERIFY(!second.findChild<QDockWidget*>(QStringLiteral("options_dock"))->isHidden());
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::OptionsPanelTest>(argc, argv);
}
#include "options_panel_test.moc"
