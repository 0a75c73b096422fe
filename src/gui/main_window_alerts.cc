// MainWindow's alerts (issue 19): the alert list's dock, the tones, the 1 Hz flash of the
// alerted targets in the video, the plan and the table, and the Alerts menu (kept apart from
// the assembly in main_window.cc). Commands go to the processing thread; what they did comes
// back as the alerts after them (AnalysisSession::AlertsChanged), so an acknowledgement shows
// at once while playback is paused.
#include "core/pipeline/pipeline.h"
#include "gui/alert_list.h"
#include "gui/alert_sound.h"
#include "gui/main_window.h"
#include "gui/plan_view.h"
#include "gui/target_selection.h"
#include "gui/target_table.h"
#include "gui/video_view.h"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

namespace lookout::gui {

void MainWindow::CreateAlertWidgets() {
  alert_list_ = new AlertList(this);
  alert_dock_ = new QDockWidget(tr("Alerts"), this);
  alert_dock_->setObjectName(QStringLiteral("alerts_dock"));  // saveState() needs names
  alert_dock_->setWidget(alert_list_);
  addDockWidget(Qt::RightDockWidgetArea, alert_dock_);
  connect(alert_list_, &AlertList::CommandRequested, this, &MainWindow::SendAlertCommand);

  sound_label_ = new QLabel(this);
  sound_label_->setObjectName(QStringLiteral("sound_status"));
  statusBar()->addPermanentWidget(sound_label_);
  sound_ = new AlertSound(this);
  const auto sound_off = [this](const QString& reason) {
    sound_label_->setText(tr("Sound off: %1").arg(reason));
    sound_label_->setToolTip(tr("Alerts are shown, not heard: %1").arg(reason));
    sound_label_->setVisible(true);
    alert_list_->SetSoundOffReason(reason);
  };
  connect(sound_, &AlertSound::Unavailable, this, sound_off);
  if (!sound_->available()) {
    sound_off(sound_->off_reason());
  } else {
    sound_label_->setVisible(false);
  }

  flash_timer_.setInterval(kFlashHalfPeriodMs);
  connect(&flash_timer_, &QTimer::timeout, this, &MainWindow::FlashTick);
}

void MainWindow::CreateAlertMenu() {
  QMenu* alerts = menuBar()->addMenu(tr("A&lerts"));
  QAction* acknowledge = alerts->addAction(tr("&Acknowledge"));
  acknowledge->setObjectName(QStringLiteral("acknowledge_action"));
  acknowledge->setShortcut(Qt::CTRL | Qt::Key_K);
  acknowledge->setStatusTip(
      tr("Acknowledge the alert selected in the list, or the first unacknowledged one"));
  connect(acknowledge, &QAction::triggered, alert_list_, &AlertList::AcknowledgeSelected);
  QAction* acknowledge_all = alerts->addAction(tr("Acknowledge a&ll"));
  acknowledge_all->setObjectName(QStringLiteral("acknowledge_all_action"));
  acknowledge_all->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_K);
  connect(acknowledge_all, &QAction::triggered, alert_list_, &AlertList::AcknowledgeAll);
  QAction* silence = alerts->addAction(tr("&Silence"));
  silence->setObjectName(QStringLiteral("silence_action"));
  silence->setShortcut(Qt::CTRL | Qt::Key_M);
  silence->setStatusTip(tr("Silence the sounding alerts; they sound again unless acknowledged"));
  connect(silence, &QAction::triggered, alert_list_, &AlertList::Silence);
  alerts->addSeparator();
  QAction* suppress = alerts->addAction(tr("Suppress alerts for the selected &target"));
  suppress->setObjectName(QStringLiteral("suppress_action"));
  connect(alerts, &QMenu::aboutToShow, this, [this, suppress] {
    const int id = selection_->selected_id();
    suppress->setEnabled(id > 0);
    suppress->setText(marks_.suppressed.count(id) ? tr("Allow alerts for target %1").arg(id)
                      : id > 0                    ? tr("Suppress alerts for target %1").arg(id)
                                                  : tr("Suppress alerts for the selected &target"));
  });
  connect(suppress, &QAction::triggered, this, [this] {
    const int id = selection_->selected_id();
    if (id <= 0) return;
    AlertCommand command;
    command.kind = marks_.suppressed.count(id) ? AlertCommand::Kind::kUnsuppressTarget
                                               : AlertCommand::Kind::kSuppressTarget;
    command.target_id = id;
    SendAlertCommand(command);
  });
}

QString MainWindow::sound_status_text() const {
  return sound_label_->isVisible() ? sound_label_->text() : QString();
}

void MainWindow::SendAlertCommand(const AlertCommand& command) {
  if (!current_) return;
  current_->ApplyAlertCommand(command);
  switch (command.kind) {
    case AlertCommand::Kind::kSuppressTarget:
      statusBar()->showMessage(tr("Alerts suppressed for target %1").arg(command.target_id), 4000);
      break;
    case AlertCommand::Kind::kUnsuppressTarget:
      statusBar()->showMessage(tr("Alerts allowed for target %1").arg(command.target_id), 4000);
      break;
    default:
      break;
  }
}

void MainWindow::OnAlertsChanged(AnalysisSession* session,
                                 std::shared_ptr<const AlertSnapshot> alerts) {
  if (session != current_ || !alerts) return;
  alerts_after_command_ = std::move(alerts);
  ShowAlerts(*alerts_after_command_, true);
}

void MainWindow::ShowAlerts(const AlertSnapshot& alerts, bool render_plan) {
  alert_list_->SetAlerts(alerts);
  sound_->SetSounding(alerts.sounding);
  static const std::vector<AisContact> kNoContacts;
  const bool with_result = shown_ && shown_->result;
  TargetAlertMarks marks = MarksFor(alerts, with_result ? shown_->result->ais : kNoContacts);
  bool flash = !marks.flashing.empty() || !marks.stations_flashing.empty();
  for (const Alert& a : alerts.alerts) flash = flash || Unacknowledged(a.state);
  if (flash && !flash_timer_.isActive()) {
    flash_on_ = true;
    flash_timer_.start();
  } else if (!flash) {
    flash_timer_.stop();
    flash_on_ = true;
  }
  marks.flash_on = flash_on_;
  alert_list_->SetFlashOn(flash_on_);
  marks_ = marks;
  video_->SetAlertMarks(marks_);
  plan_->SetAlertMarks(marks_);
  table_->SetAlertMarks(marks_);
  if (render_plan) plan_->Render();
}

void MainWindow::HoldAlertFlash(bool hold) {
  flash_held_ = hold;
  if (hold && !flash_on_) FlashTick();  // to the lit phase now
}

void MainWindow::FlashTick() {
  if (flash_held_ && flash_on_) return;
  flash_on_ = !flash_on_;
  marks_.flash_on = flash_on_;
  alert_list_->SetFlashOn(flash_on_);
  video_->SetAlertMarks(marks_);
  table_->SetAlertMarks(marks_);
  plan_->SetAlertMarks(marks_);
  if (!marks_.flashing.empty() || !marks_.stations_flashing.empty()) plan_->Render();
}

void MainWindow::ClearAlerts() {
  alerts_after_command_.reset();
  alert_list_->Clear();
  alert_list_->SetTimeFormatter({});
  sound_->SetSounding(std::nullopt);
  flash_timer_.stop();
  flash_on_ = true;
  marks_ = TargetAlertMarks();
  video_->SetAlertMarks(marks_);
  plan_->SetAlertMarks(marks_);
  table_->SetAlertMarks(marks_);
}

void MainWindow::ApplyAlertOptions() {
  const TargetAlertOptions& o = options_->alerts.targets;
  alert_list_->SetSilenceSeconds(options_->alerts.silence_s);
  std::optional<PlanGuardZone> zone;
  if (o.guard_zone) {
    zone =
        PlanGuardZone{o.guard_min_range_m, o.guard_max_range_m, o.guard_from_deg, o.guard_to_deg};
  }
  plan_->SetGuardZone(zone);
}

}  // namespace lookout::gui
