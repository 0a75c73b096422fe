#include "gui/target_table_model.h"

#include "gui/display_colors.h"
#include "gui/display_format.h"
#include "gui/palette.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <QBrush>
#include <QFont>
#include <QString>

namespace lookout::gui {
namespace {

QString StateText(const Target& t) {
  const QString state = QString::fromLatin1(TrackStateName(t.state));
  return t.origin == TargetOrigin::kManual ? QObject::tr("%1 (manual)").arg(state) : state;
}

double SortValue(const Target& t, int column) {
  const auto known = [](double v) {
    return std::isfinite(v) ? v : std::numeric_limits<double>::max();
  };
  switch (column) {
    case TargetTableModel::kNumber:
      return t.id;
    case TargetTableModel::kState:
      return static_cast<double>(t.state);
    case TargetTableModel::kRangeNm:
    case TargetTableModel::kRangeM:
      return known(t.range_m);
    case TargetTableModel::kBearing:
      return known(t.bearing_deg);
    case TargetTableModel::kCourse:
      return known(t.course_deg);
    case TargetTableModel::kSpeed:
      return known(t.speed_kn);
    case TargetTableModel::kCpa:
      return known(t.cpa_m);
    case TargetTableModel::kTcpa:
      // Passed targets (negative TCPA) after the approaching ones.
      return t.tcpa_s >= 0.0 ? t.tcpa_s : std::numeric_limits<double>::max();
    case TargetTableModel::kConfidence:
      return known(t.confidence);
    default:
      return 0.0;
  }
}

QString CellText(const Target& t, int column) {
  switch (column) {
    case TargetTableModel::kNumber:
      return QString::number(t.id);
    case TargetTableModel::kState:
      return StateText(t);
    case TargetTableModel::kRangeNm:
      return FormatRangeNm(t.range_m);
    case TargetTableModel::kRangeM:
      return FormatRangeMetres(t.range_m);
    case TargetTableModel::kBearing:
      return FormatAngle(t.bearing_deg);
    case TargetTableModel::kCourse:
      return FormatAngle(t.course_deg);
    case TargetTableModel::kSpeed:
      return FormatSpeed(t.speed_kn);
    case TargetTableModel::kCpa:
      return FormatRangeNm(t.cpa_m);
    case TargetTableModel::kTcpa:
      return FormatTcpa(t.tcpa_s);
    case TargetTableModel::kConfidence:
      return std::isfinite(t.confidence)
                 ? QStringLiteral("%1 %").arg(std::lround(t.confidence * 100))
                 : QStringLiteral("—");
    default:
      return {};
  }
}

}  // namespace

void TargetTableModel::SetTargets(const std::vector<Target>& targets) {
  std::set<int> incoming;
  for (const Target& t : targets) incoming.insert(t.id);
  // Remove rows whose numbers are gone, from the bottom up so row numbers stay valid.
  for (int row = static_cast<int>(targets_.size()) - 1; row >= 0; --row) {
    if (incoming.count(targets_[static_cast<size_t>(row)].id)) continue;
    beginRemoveRows({}, row, row);
    targets_.erase(targets_.begin() + row);
    endRemoveRows();
  }
  for (const Target& t : targets) {
    const int row = RowOf(t.id);
    if (row >= 0) {
      targets_[static_cast<size_t>(row)] = t;
      continue;
    }
    const int end = static_cast<int>(targets_.size());
    beginInsertRows({}, end, end);
    targets_.push_back(t);
    endInsertRows();
  }
  if (!targets_.empty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(targets_.size()) - 1, kColumnCount - 1));
  }
}

void TargetTableModel::SetAlertMarks(const TargetAlertMarks& marks) {
  if (marks == marks_) return;
  marks_ = marks;
  if (!targets_.empty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(targets_.size()) - 1, kColumnCount - 1));
  }
}

int TargetTableModel::RowOf(int id) const {
  const auto it =
      std::find_if(targets_.begin(), targets_.end(), [id](const Target& t) { return t.id == id; });
  return it == targets_.end() ? -1 : static_cast<int>(it - targets_.begin());
}

int TargetTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(targets_.size());
}

int TargetTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant TargetTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Target& t = targets_[static_cast<size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      if (index.column() == kState && marks_.suppressed.count(t.id)) {
        return tr("%1, alerts suppressed").arg(CellText(t, index.column()));
      }
      return CellText(t, index.column());
    case Qt::BackgroundRole:
    case Qt::ForegroundRole: {
      // Lit in the alert's colour while it flashes; text in that colour once acknowledged.
      const DisplayColors& colors = ColorsFor(CurrentPalette());
      const std::optional<QColor> alert = marks_.ColorOf(t.id, colors);
      if (!alert) return {};
      const bool flashing = marks_.flashing.count(t.id) > 0;
      if (role == Qt::BackgroundRole) {
        if (!flashing) return {};
        if (colors.alert_row_brightness >= 1.0) return QBrush(*alert);
        return QBrush(alert->darker(
            static_cast<int>(std::lround(100.0 / std::max(0.1, colors.alert_row_brightness)))));
      }
      return QBrush(flashing ? colors.alert_row_text : *alert);
    }
    case Qt::FontRole:
      if (!marks_.alerted.count(t.id)) return {};
      {
        QFont bold;
        bold.setBold(true);
        return bold;
      }
    case kSortRole:
      return SortValue(t, index.column());
    case kIdRole:
      return t.id;
    case Qt::TextAlignmentRole:
      return index.column() == kState ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                      : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    default:
      return {};
  }
}

QVariant TargetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kCourse:
        return tr("Course over ground, clockwise from own heading");
      case kBearing:
        return tr("Bearing clockwise from own heading");
      case kCpa:
        return tr("Closest point of approach");
      case kTcpa:
        return tr("Time to the closest point of approach (min:s); negative once passed");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  static const char* const kHeaders[kColumnCount] = {
      QT_TR_NOOP("No."),     QT_TR_NOOP("State"),  QT_TR_NOOP("Range"), QT_TR_NOOP("Range m"),
      QT_TR_NOOP("Bearing"), QT_TR_NOOP("Course"), QT_TR_NOOP("Speed"), QT_TR_NOOP("CPA"),
      QT_TR_NOOP("TCPA"),    QT_TR_NOOP("Conf.")};
  return section >= 0 && section < kColumnCount ? tr(kHeaders[section]) : QVariant();
}

}  // namespace lookout::gui
