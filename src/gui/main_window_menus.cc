// MainWindow's menus and the view settings they carry (kept apart from the assembly in
// main_window.cc). Each choice is applied and stored in QSettings when made.
#include "gui/calibration/camera_pair_wizard.h"
#include "gui/calibration/hull_points_wizard.h"
#include "gui/main_window.h"
#include "gui/plan_view.h"
#include "gui/playback_bar.h"
#include "gui/recent_recordings.h"
#include "gui/settings.h"
#include "gui/target_selection.h"
#include "gui/video_view.h"

#include <cmath>

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>

namespace lookout::gui {
namespace {

// A group of exclusive checkable actions, one per (text, value).
template <typename T>
QActionGroup* AddChoices(QMenu* menu, QObject* owner,
                         const std::vector<std::pair<QString, T>>& choices, const T& current) {
  auto* group = new QActionGroup(owner);
  for (const auto& [text, value] : choices) {
    QAction* action = menu->addAction(text);
    action->setCheckable(true);
    action->setData(QVariant::fromValue(value));
    action->setChecked(value == current);
    group->addAction(action);
  }
  return group;
}

// Checks and triggers the action of `group` whose data is nearest to `value`.
void ChooseNearest(QActionGroup* group, double value) {
  QAction* best = nullptr;
  for (QAction* action : group->actions()) {
    if (!best ||
        std::fabs(action->data().toDouble() - value) < std::fabs(best->data().toDouble() - value)) {
      best = action;
    }
  }
  if (best) best->trigger();
}

void ChooseText(QActionGroup* group, const QString& value) {
  for (QAction* action : group->actions()) {
    if (action->data().toString() == value) action->trigger();
  }
}

}  // namespace

void MainWindow::CreateMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open recording…"));
  open->setShortcut(QKeySequence::Open);
  connect(open, &QAction::triggered, this, &MainWindow::ChooseRecording);
  recent_ = new RecentRecordings(file->addMenu(tr("Open &recent")), this);
  connect(recent_, &RecentRecordings::OpenRequested, this, &MainWindow::OpenRecording);
  file->addSeparator();
  QAction* connect_cameras = file->addAction(tr("Connect &cameras…"));
  connect_cameras->setObjectName(QStringLiteral("connect_cameras_action"));
  connect_cameras->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_O);
  connect(connect_cameras, &QAction::triggered, this, &MainWindow::OpenConnectDialog);
  QAction* disconnect_cameras = file->addAction(tr("&Disconnect cameras"));
  connect(disconnect_cameras, &QAction::triggered, this, [this] {
    if (live()) MakeCurrent(nullptr);
  });
  connect(file, &QMenu::aboutToShow, this,
          [this, disconnect_cameras] { disconnect_cameras->setEnabled(live() != nullptr); });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  play_action_ = playback->addAction(tr("&Play"));
  play_action_->setShortcut(Qt::Key_Space);
  connect(play_action_, &QAction::triggered, this, &MainWindow::TogglePlay);
  QAction* forward = playback->addAction(tr("Step &forward"));
  forward->setShortcut(Qt::Key_Right);
  connect(forward, &QAction::triggered, this, [this] { Step(1); });
  QAction* backward = playback->addAction(tr("Step &backward"));
  backward->setShortcut(Qt::Key_Left);
  connect(backward, &QAction::triggered, this, [this] { Step(-1); });
  QAction* loop = playback->addAction(tr("&Loop"));
  loop->setCheckable(true);
  loop->setShortcut(Qt::Key_L);
  connect(loop, &QAction::toggled, bar_, &PlaybackBar::SetLoop);
  connect(bar_, &PlaybackBar::LoopChanged, loop, &QAction::setChecked);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  layout_group_ = AddChoices<QString>(view->addMenu(tr("&Video")), this,
                                      {{tr("&Both cameras"), QStringLiteral("both")},
                                       {tr("&Left camera"), QStringLiteral("left")},
                                       {tr("&Right camera"), QStringLiteral("right")}},
                                      QStringLiteral("both"));
  connect(layout_group_, &QActionGroup::triggered, this, [this](QAction* action) {
    const QString value = action->data().toString();
    video_->SetVideoLayout(value == QLatin1String("left")    ? VideoLayout::kLeft
                           : value == QLatin1String("right") ? VideoLayout::kRight
                                                             : VideoLayout::kBoth);
    QSettings().setValue(settings::kVideoLayout, value);
  });
  QMenu* overlays = view->addMenu(tr("&Overlays"));
  const OverlaySwitches defaults;
  const std::vector<std::tuple<QString, const char*, bool OverlaySwitches::*>> switches = {
      {tr("&Horizon line"), settings::kOverlayHorizon, &OverlaySwitches::horizon},
      {tr("&Salient points"), settings::kOverlaySalient, &OverlaySwitches::salient},
      {tr("Verified &matches"), settings::kOverlayMatches, &OverlaySwitches::matches},
      {tr("&Clusters"), settings::kOverlayClusters, &OverlaySwitches::clusters},
      {tr("&Target boxes"), settings::kOverlayTargets, &OverlaySwitches::targets}};
  for (const auto& [text, key, member] : switches) {
    QAction* action = overlays->addAction(text);
    action->setCheckable(true);
    action->setChecked(defaults.*member);
    connect(action, &QAction::toggled, this, [this, key = key, member = member](bool on) {
      OverlaySwitches now = video_->overlays();
      now.*member = on;
      video_->SetOverlays(now);
      QSettings().setValue(key, on);
    });
    overlay_actions_.emplace_back(key, action);
  }
  levelled_action_ = view->addAction(tr("Le&velled video (sea-sky line level)"));
  levelled_action_->setCheckable(true);
  connect(levelled_action_, &QAction::toggled, this, [this](bool on) {
    video_->SetLevelled(on);
    QSettings().setValue(settings::kVideoLevelled, on);
  });
  QAction* fit = view->addAction(tr("&Fit video"));
  fit->setShortcut(Qt::Key_0);
  connect(fit, &QAction::triggered, video_, &VideoView::ResetZoom);
  view->addSeparator();

  std::vector<std::pair<QString, double>> ranges;
  for (const double nm : PlanRangesNm()) ranges.emplace_back(tr("%1 NM").arg(nm), nm);
  range_group_ = AddChoices(view->addMenu(tr("Plan &range")), this, ranges, plan_->range_nm());
  connect(range_group_, &QActionGroup::triggered, this, [this](QAction* action) {
    plan_->SetRangeNm(action->data().toDouble());
    plan_->Render();
  });
  connect(plan_, &PlanView::RangeChanged, this, [this](double nm) {  // also from the wheel
    for (QAction* action : range_group_->actions()) {
      if (action->data().toDouble() == nm) action->setChecked(true);
    }
    QSettings().setValue(settings::kPlanRangeNm, nm);
  });
  std::vector<std::pair<QString, int>> minutes;
  for (int m = 1; m <= 12; ++m) minutes.emplace_back(tr("%1 min").arg(m), m);
  vector_group_ =
      AddChoices(view->addMenu(tr("&Vector time")), this, minutes, plan_->vector_minutes());
  connect(vector_group_, &QActionGroup::triggered, this, [this](QAction* action) {
    plan_->SetVectorMinutes(action->data().toInt());
    plan_->Render();
    QSettings().setValue(settings::kPlanVectorMinutes, action->data().toInt());
  });
  orientation_group_ = AddChoices<QString>(view->addMenu(tr("Plan &orientation")), this,
                                           {{tr("&Head up"), QStringLiteral("head")},
                                            {tr("&North up"), QStringLiteral("north")},
                                            {tr("&Course up"), QStringLiteral("course")}},
                                           QStringLiteral("head"));
  connect(orientation_group_, &QActionGroup::triggered, this, [this](QAction* action) {
    const QString value = action->data().toString();
    plan_->SetOrientation(value == QLatin1String("north")    ? PlanOrientation::kNorthUp
                          : value == QLatin1String("course") ? PlanOrientation::kCourseUp
                                                             : PlanOrientation::kHeadUp);
    plan_->Render();
    QSettings().setValue(settings::kPlanOrientation, value);
  });
  true_vectors_action_ = view->addAction(tr("&True vectors (off: relative)"));
  true_vectors_action_->setCheckable(true);
  true_vectors_action_->setChecked(plan_->true_vectors());
  connect(true_vectors_action_, &QAction::toggled, this, [this](bool on) {
    plan_->SetTrueVectors(on);
    plan_->Render();
    QSettings().setValue(settings::kPlanTrueVectors, on);
  });
  view->addSeparator();
  std::vector<std::pair<QString, QString>> palettes;
  for (const QString& name : PaletteNames()) {
    palettes.emplace_back(name.left(1).toUpper() + name.mid(1), name);
  }
  palette_group_ =
      AddChoices(view->addMenu(tr("&Palette")), this, palettes, PaletteName(CurrentPalette()));
  connect(palette_group_, &QActionGroup::triggered, this,
          [this](QAction* action) { SetPalette(*ParsePalette(action->data().toString())); });
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* tools = menuBar()->addMenu(tr("T&ools"));
  QAction* pair = tools->addAction(tr("&Calibrate camera pair…"));
  pair->setObjectName(QStringLiteral("calibrate_pair_action"));
  connect(pair, &QAction::triggered, this, &MainWindow::OpenCameraPairWizard);
  QAction* hull = tools->addAction(tr("&Hull points…"));
  hull->setObjectName(QStringLiteral("hull_points_action"));
  connect(hull, &QAction::triggered, this, &MainWindow::OpenHullPointsWizard);
  QAction* navigation = tools->addAction(tr("&Navigation and bridge network…"));
  navigation->setObjectName(QStringLiteral("navigation_action"));
  navigation->setStatusTip(
      tr("Own ship and AIS from the bridge's NMEA network; targets and alerts out to ECDIS, "
         "OpenCPN or a central alert display"));
  connect(navigation, &QAction::triggered, this, &MainWindow::OpenNavigationDialog);

  QMenu* targets = menuBar()->addMenu(tr("&Targets"));
  acquire_action_ = targets->addAction(tr("&Acquire target (click it in the left video)"));
  acquire_action_->setCheckable(true);
  acquire_action_->setShortcut(Qt::Key_A);
  acquire_action_->setStatusTip(
      tr("The next click in the left video starts a manual target "
         "there (Shift+click does it at once)"));
  connect(acquire_action_, &QAction::toggled, video_, &VideoView::SetAcquireArmed);
  QAction* cancel = targets->addAction(tr("&Cancel selected target"));
  cancel->setShortcut(QKeySequence::Delete);
  connect(cancel, &QAction::triggered, this, [this] {
    if (current_ && selection_->selected_id() > 0)
      current_->CancelTarget(selection_->selected_id());
  });
  QAction* cancel_all = targets->addAction(tr("Cancel &all targets"));
  cancel_all->setShortcut(Qt::SHIFT | Qt::Key_Delete);
  connect(cancel_all, &QAction::triggered, this, [this] {
    if (current_) current_->CancelAllTargets();
  });
  CreateAlertMenu();
}

QWidget* MainWindow::OpenCameraPairWizard() {
  auto* wizard = new CameraPairWizard(playback() ? summary_.dir : QString(), this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &CameraPairWizard::RigApplied, this, &MainWindow::ApplyRig);
  connect(wizard, &CameraPairWizard::ConnectCamerasRequested, this, &MainWindow::OpenConnectDialog);
  wizard->show();
  return wizard;
}

QWidget* MainWindow::OpenHullPointsWizard() {
  // The rig the open recording is processed with: an applied one, else its own.
  const QString rig = !applied_rig_.isEmpty() ? applied_rig_
                      : playback() ? QDir(summary_.dir).filePath(QStringLiteral("calibration.yaml"))
                                   : QString();
  auto* wizard = new HullPointsWizard(playback() ? summary_.dir : QString(), rig, this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &HullPointsWizard::RigApplied, this, &MainWindow::ApplyRig);
  wizard->show();
  return wizard;
}

void MainWindow::SetLevelledVideo(bool levelled) { levelled_action_->setChecked(levelled); }

void MainWindow::SetPlanOrientation(const QString& orientation) {
  ChooseText(orientation_group_, orientation);
}

void MainWindow::RestoreLayout() {
  QSettings s;
  restoreGeometry(s.value(settings::kWindowGeometry).toByteArray());
  restoreState(s.value(settings::kWindowState).toByteArray());
  ChooseText(layout_group_,
             s.value(settings::kVideoLayout, settings::kVideoLayoutDefault).toString());
  for (const auto& [key, action] : overlay_actions_) {
    action->setChecked(s.value(key, action->isChecked()).toBool());
  }
  levelled_action_->setChecked(s.value(settings::kVideoLevelled, false).toBool());
  ChooseNearest(range_group_,
                s.value(settings::kPlanRangeNm, settings::kPlanRangeNmDefault).toDouble());
  ChooseNearest(
      vector_group_,
      s.value(settings::kPlanVectorMinutes, settings::kPlanVectorMinutesDefault).toDouble());
  true_vectors_action_->setChecked(
      s.value(settings::kPlanTrueVectors, settings::kPlanTrueVectorsDefault).toBool());
  ChooseText(orientation_group_,
             s.value(settings::kPlanOrientation, settings::kPlanOrientationDefault).toString());
  bar_->SetRate(s.value(settings::kPlaybackRate, settings::kPlaybackRateDefault).toDouble());
  bar_->SetLoop(s.value(settings::kPlaybackLoop, settings::kPlaybackLoopDefault).toBool());
}

void MainWindow::SaveLayout() const {
  QSettings s;
  s.setValue(settings::kWindowGeometry, saveGeometry());
  s.setValue(settings::kWindowState, saveState());
}

}  // namespace lookout::gui
