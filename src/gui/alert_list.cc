#include "gui/alert_list.h"

#include "gui/alert_list_model.h"
#include "gui/alert_marks.h"
#include "gui/alert_symbols.h"
#include "gui/display_colors.h"
#include "gui/palette.h"

#include <cmath>
#include <utility>

#include "ui_alert_list.h"
#include <QEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QSortFilterProxyModel>
#include <QStringList>

namespace lookout::gui {

AlertList::AlertList(QWidget* parent)
    : QWidget(parent),
      ui_(std::make_unique<Ui::AlertList>()),
      model_(new AlertListModel(this)),
      proxy_(new QSortFilterProxyModel(this)) {
  qRegisterMetaType<AlertCommand>();
  ui_->setupUi(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(AlertListModel::kRankRole);
  proxy_->setDynamicSortFilter(true);  // keeps the engine's order while alerts change
  proxy_->sort(0, Qt::AscendingOrder);
  QTableView* view = ui_->alert_view;
  view->setModel(proxy_);
  view->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view->horizontalHeader()->setSectionResizeMode(AlertListModel::kText, QHeaderView::Stretch);
  view->setIconSize(QSize(18, 18));
  setMinimumHeight(fontMetrics().height() * 6);
  connect(ui_->acknowledge_button, &QPushButton::clicked, this, &AlertList::AcknowledgeSelected);
  connect(ui_->acknowledge_all_button, &QPushButton::clicked, this, &AlertList::AcknowledgeAll);
  connect(ui_->silence_button, &QPushButton::clicked, this, &AlertList::Silence);
  connect(view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &AlertList::UpdateControls);
  UpdateControls();
}

AlertList::~AlertList() = default;

void AlertList::SetAlerts(const AlertSnapshot& snapshot) {
  snapshot_ = snapshot;
  model_->SetAlerts(snapshot.alerts);
  UpdateControls();
}

void AlertList::SetFlashOn(bool on) { model_->SetFlashOn(on); }

void AlertList::SetTimeFormatter(std::function<QString(double)> format) {
  model_->SetTimeFormatter(std::move(format));
}

void AlertList::SetSilenceSeconds(double silence_s) {
  ui_->silence_button->setText(tr("Silence (%1 s)").arg(std::lround(silence_s)));
}

void AlertList::SetSoundOffReason(const QString& reason) {
  sound_off_ = reason;
  UpdateControls();
}

std::optional<AlertKey> AlertList::SelectedKey() const {
  const QModelIndexList rows = ui_->alert_view->selectionModel()->selectedRows();
  if (rows.isEmpty()) return std::nullopt;
  return AlertKey{rows.front().data(AlertListModel::kIdentifierRole).toInt(),
                  rows.front().data(AlertListModel::kInstanceRole).toInt()};
}

std::optional<AlertKey> AlertList::AcknowledgeTarget() const {
  const auto acknowledgeable = [](const Alert& a) {
    return Unacknowledged(a.state) && a.priority != AlertPriority::kCaution;
  };
  if (const std::optional<AlertKey> selected = SelectedKey()) {
    const Alert* a = model_->Find(*selected);
    if (a && acknowledgeable(*a)) return selected;
  }
  for (const Alert& a : snapshot_.alerts) {  // the engine's order: alarms first, newest first
    if (acknowledgeable(a)) return a.key;
  }
  return std::nullopt;
}

void AlertList::Select(const AlertKey& key) {
  for (int row = 0; row < proxy_->rowCount(); ++row) {
    const QModelIndex at = proxy_->index(row, 0);
    if (at.data(AlertListModel::kIdentifierRole).toInt() == key.identifier &&
        at.data(AlertListModel::kInstanceRole).toInt() == key.instance) {
      ui_->alert_view->selectionModel()->select(
          at, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
      ui_->alert_view->scrollTo(at);
      return;
    }
  }
}

void AlertList::AcknowledgeSelected() {
  const std::optional<AlertKey> key = AcknowledgeTarget();
  if (!key) return;
  AlertCommand command;
  command.kind = AlertCommand::Kind::kAcknowledge;
  command.key = *key;
  emit CommandRequested(command);
}

void AlertList::AcknowledgeAll() {
  AlertCommand command;
  command.kind = AlertCommand::Kind::kAcknowledgeAll;
  emit CommandRequested(command);
}

void AlertList::Silence() {
  AlertCommand command;
  command.kind = AlertCommand::Kind::kSilenceAll;
  emit CommandRequested(command);
}

QString AlertList::summary_text() const { return ui_->summary->text(); }

void AlertList::UpdateControls() {
  int unacknowledged = 0;
  for (const Alert& a : snapshot_.alerts) {
    if (Unacknowledged(a.state) && a.priority != AlertPriority::kCaution) ++unacknowledged;
  }
  ui_->acknowledge_button->setEnabled(AcknowledgeTarget().has_value());
  ui_->acknowledge_all_button->setEnabled(unacknowledged > 0);
  ui_->silence_button->setEnabled(snapshot_.sounding.has_value());

  QStringList parts;
  if (snapshot_.alerts.empty()) {
    parts << tr("No alerts");
  } else {
    const int count = static_cast<int>(snapshot_.alerts.size());
    parts << (count == 1 ? tr("1 alert") : tr("%1 alerts").arg(count));
    if (unacknowledged > 0) parts.back() += tr(", %1 unacknowledged").arg(unacknowledged);
  }
  if (snapshot_.sounding) {
    parts << (sound_off_.isEmpty() ? tr("%1 sounding") : tr("%1 (sound off)"))
                 .arg(AlertPriorityText(*snapshot_.sounding).toUpper());
  } else if (!sound_off_.isEmpty()) {
    parts << tr("sound off");
  }
  QString text = parts.join(QStringLiteral(" · "));
  if (!snapshot_.suppressed.empty()) {
    QStringList numbers;
    for (const int id : snapshot_.suppressed) numbers << QString::number(id);
    text += QLatin1Char('\n') + tr("Alerts suppressed for target %1").arg(numbers.join(", "));
  }
  ui_->summary->setText(text);
  ui_->summary->setToolTip(sound_off_.isEmpty() ? QString() : tr("Sound off: %1").arg(sound_off_));
  // An unacknowledged alarm or warning colours the line in its priority's colour.
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  QString style;
  for (const Alert& a : snapshot_.alerts) {
    if (!Unacknowledged(a.state) || a.priority == AlertPriority::kCaution) continue;
    style = QStringLiteral("QLabel { color: %1; font-weight: bold; }")
                .arg(AlertColor(a.priority, colors).name());
    break;  // the list's order: the highest priority first
  }
  ui_->summary->setStyleSheet(style);
}

void AlertList::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() != QEvent::PaletteChange) return;
  model_->RefreshColors();
  UpdateControls();
}

}  // namespace lookout::gui
