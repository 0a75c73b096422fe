#include "gui/alert_list_model.h"

#include "gui/alert_marks.h"
#include "gui/alert_symbols.h"
#include "gui/palette.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <QFont>
#include <QGuiApplication>

namespace lookout::gui {
namespace {

constexpr int kSymbolPx = 18;

}  // namespace

QString FormatAlertTime(double time_s) {
  if (!std::isfinite(time_s)) return QStringLiteral("—");
  const long total = std::lround(std::max(0.0, time_s));
  const long hours = total / 3600, minutes = total / 60 % 60, seconds = total % 60;
  if (hours > 0) {
    return QStringLiteral("%1:%2:%3")
        .arg(hours)
        .arg(minutes, 2, 10, QLatin1Char('0'))
        .arg(seconds, 2, 10, QLatin1Char('0'));
  }
  return QStringLiteral("%1:%2").arg(minutes).arg(seconds, 2, 10, QLatin1Char('0'));
}

void AlertListModel::SetAlerts(const std::vector<Alert>& alerts) {
  std::set<AlertKey> incoming;
  for (const Alert& a : alerts) incoming.insert(a.key);
  for (int row = static_cast<int>(alerts_.size()) - 1; row >= 0; --row) {
    if (incoming.count(alerts_[static_cast<size_t>(row)].key)) continue;
    beginRemoveRows({}, row, row);
    alerts_.erase(alerts_.begin() + row);
    ranks_.erase(ranks_.begin() + row);
    endRemoveRows();
  }
  for (size_t rank = 0; rank < alerts.size(); ++rank) {
    const Alert& a = alerts[rank];
    const int row = RowOf(a.key);
    if (row >= 0) {
      alerts_[static_cast<size_t>(row)] = a;
      ranks_[static_cast<size_t>(row)] = static_cast<int>(rank);
      continue;
    }
    const int end = static_cast<int>(alerts_.size());
    beginInsertRows({}, end, end);
    alerts_.push_back(a);
    ranks_.push_back(static_cast<int>(rank));
    endInsertRows();
  }
  if (!alerts_.empty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(alerts_.size()) - 1, kColumnCount - 1));
  }
}

const Alert* AlertListModel::Find(const AlertKey& key) const {
  const int row = RowOf(key);
  return row < 0 ? nullptr : &alerts_[static_cast<size_t>(row)];
}

int AlertListModel::RowOf(const AlertKey& key) const {
  for (size_t row = 0; row < alerts_.size(); ++row) {
    if (alerts_[row].key == key) return static_cast<int>(row);
  }
  return -1;
}

void AlertListModel::SetTimeFormatter(std::function<QString(double)> format) {
  format_time_ = std::move(format);
  if (!alerts_.empty()) {
    emit dataChanged(index(0, kTime), index(static_cast<int>(alerts_.size()) - 1, kTime));
  }
}

void AlertListModel::SetFlashOn(bool on) {
  if (on == flash_on_) return;
  flash_on_ = on;
  for (size_t row = 0; row < alerts_.size(); ++row) {
    if (!Unacknowledged(alerts_[row].state)) continue;
    const QModelIndex at = index(static_cast<int>(row), kPriority);
    emit dataChanged(at, at, {Qt::DecorationRole});
  }
}

void AlertListModel::RefreshColors() {
  if (alerts_.empty()) return;
  emit dataChanged(index(0, 0), index(static_cast<int>(alerts_.size()) - 1, kColumnCount - 1));
}

int AlertListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(alerts_.size());
}

int AlertListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant AlertListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Alert& a = alerts_[static_cast<size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      switch (index.column()) {
        case kPriority:
          return AlertPriorityText(a.priority);
        case kTime:
          return format_time_ ? format_time_(a.raised_s) : FormatAlertTime(a.raised_s);
        case kText:
          return QString::fromStdString(a.text);
        case kState:
          return AlertStateText(a.state);
        default:
          return {};
      }
    case Qt::DecorationRole:
      if (index.column() != kPriority) return {};
      return AlertSymbolIcon(a.priority, a.state, ColorsFor(CurrentPalette()),
                             flash_on_ || !Unacknowledged(a.state), kSymbolPx,
                             qGuiApp ? qGuiApp->devicePixelRatio() : 1.0);
    case Qt::ToolTipRole:
      return tr("%1 %2 (instance %3), category %4, revision %5")
          .arg(AlertPriorityText(a.priority))
          .arg(a.key.identifier)
          .arg(a.key.instance)
          .arg(a.category == AlertCategory::kA ? QStringLiteral("A") : QStringLiteral("B"))
          .arg(a.revision);
    case Qt::FontRole:
      if (Unacknowledged(a.state) && a.priority != AlertPriority::kCaution) {
        QFont bold;
        bold.setBold(true);
        return bold;
      }
      return {};
    case kRankRole:
      return ranks_[static_cast<size_t>(index.row())];
    case kIdentifierRole:
      return a.key.identifier;
    case kInstanceRole:
      return a.key.instance;
    default:
      return {};
  }
}

QVariant AlertListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kPriority:
      return tr("Priority");
    case kTime:
      return tr("Time");
    case kText:
      return tr("Alert");
    case kState:
      return tr("State");
    default:
      return {};
  }
}

}  // namespace lookout::gui
