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

constexpr double kMinCourseSpeedKn = 0.5;

QString StateText(const TargetRow& row) {
  const Target& t = row.target;
  const QString state = QString::fromLatin1(TrackStateName(t.state));
  if (row.source == TargetSource::kAis) return state;
  if (t.origin == TargetOrigin::kManual) return QObject::tr("%1 (manual)").arg(state);
  if (t.state == TrackState::kTracking && !t.vector_valid)
    return QObject::tr("%1, vector acquiring").arg(state);
  return state;
}

QString SourceText(const TargetRow& row) {
  switch (row.source) {
    case TargetSource::kFused:
      return QObject::tr("camera + AIS");
    case TargetSource::kAis:
      return QObject::tr("AIS");
    case TargetSource::kCamera:
      break;
  }
  if (row.candidate_mmsi != 0) return QObject::tr("camera, AIS pairing");
  return row.ais_present ? QObject::tr("camera, no AIS") : QObject::tr("camera");
}

QString NameText(const TargetRow& row) {
  if (row.mmsi == 0) return QStringLiteral("—");
  return row.name.isEmpty() ? QString::number(row.mmsi)
                            : QStringLiteral("%1 (%2)").arg(row.name).arg(row.mmsi);
}

// Course, speed, CPA and TCPA are the vector: shown with their ± once valid, else provisional.
bool IsVectorColumn(int column) {
  return column == TargetTableModel::kCourse || column == TargetTableModel::kSpeed ||
         column == TargetTableModel::kCpa || column == TargetTableModel::kTcpa ||
         column == TargetTableModel::kBcr || column == TargetTableModel::kBct;
}

bool Provisional(const Target& t, int column) {
  return IsVectorColumn(column) && t.state != TrackState::kAcquiring && !t.vector_valid;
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
    case TargetTableModel::kBcr:
      return known(t.bcr_m);
    case TargetTableModel::kBct:
      return std::isfinite(t.bct_s) && t.bct_s >= 0.0 ? t.bct_s
                                                      : std::numeric_limits<double>::max();
    case TargetTableModel::kConfidence:
      return known(t.confidence);
    default:
      return 0.0;
  }
}

// "±3°", "±0.4 kn" after a valid vector's course and speed; empty when unknown.
QString Plusminus(double sd, int decimals, const QString& unit) {
  if (!std::isfinite(sd)) return {};
  return QStringLiteral(" ±%1%2").arg(sd, 0, 'f', decimals).arg(unit);
}

QString CellText(const TargetRow& row, int column) {
  const Target& t = row.target;
  // The ± only with a valid vector of a camera target, and only after a value.
  const bool with_sd = row.source != TargetSource::kAis && t.vector_valid &&
                       t.state != TrackState::kAcquiring && std::isfinite(t.course_deg) &&
                       std::isfinite(t.speed_kn);
  switch (column) {
    case TargetTableModel::kNumber:
      return row.source == TargetSource::kAis ? QObject::tr("AIS") : QString::number(t.id);
    case TargetTableModel::kState:
      return StateText(row);
    case TargetTableModel::kSource:
      return SourceText(row);
    case TargetTableModel::kName:
      return NameText(row);
    case TargetTableModel::kRangeNm:
      return FormatRangeNm(t.range_m);
    case TargetTableModel::kRangeM:
      return FormatRangeMetres(t.range_m);
    case TargetTableModel::kBearing:
      return FormatDirection(t.bearing_deg, row.heading_deg);
    case TargetTableModel::kCourse:
      // A target all but stopped (a buoy, a drifting boat) has no course to speak of.
      if (t.vector_valid && t.speed_kn < kMinCourseSpeedKn) return QObject::tr("drifting");
      return FormatDirection(t.course_deg, row.heading_deg) +
             (with_sd ? Plusminus(t.course_sd_deg, 0, QStringLiteral("°")) : QString());
    case TargetTableModel::kSpeed:
      return FormatSpeed(t.speed_kn) +
             (with_sd ? Plusminus(t.speed_sd_kn, 1, QString()) : QString());
    case TargetTableModel::kCpa:
      return FormatRangeNm(t.cpa_m);
    case TargetTableModel::kTcpa:
      return FormatTcpa(t.tcpa_s);
    case TargetTableModel::kBcr:
      return FormatRangeNm(t.bcr_m);
    case TargetTableModel::kBct:
      return FormatTcpa(t.bct_s);
    case TargetTableModel::kConfidence:
      return std::isfinite(t.confidence)
                 ? QStringLiteral("%1 %").arg(std::lround(t.confidence * 100))
                 : QStringLiteral("—");
    default:
      return {};
  }
}

}  // namespace

void TargetTableModel::SetRows(const std::vector<TargetRow>& rows) {
  targets_.clear();
  for (const TargetRow& r : rows) {
    if (r.source != TargetSource::kAis) targets_.push_back(r.target);
  }
  std::set<int> incoming;
  for (const TargetRow& r : rows) incoming.insert(r.target.id);
  // Remove rows whose numbers are gone, from the bottom up so row numbers stay valid.
  for (int row = static_cast<int>(rows_.size()) - 1; row >= 0; --row) {
    if (incoming.count(rows_[static_cast<size_t>(row)].target.id)) continue;
    beginRemoveRows({}, row, row);
    rows_.erase(rows_.begin() + row);
    endRemoveRows();
  }
  for (const TargetRow& r : rows) {
    const int row = RowOf(r.target.id);
    if (row >= 0) {
      rows_[static_cast<size_t>(row)] = r;
      continue;
    }
    const int end = static_cast<int>(rows_.size());
    beginInsertRows({}, end, end);
    rows_.push_back(r);
    endInsertRows();
  }
  if (!rows_.empty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(rows_.size()) - 1, kColumnCount - 1));
  }
}

void TargetTableModel::SetAlertMarks(const TargetAlertMarks& marks) {
  if (marks == marks_) return;
  marks_ = marks;
  if (!rows_.empty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(rows_.size()) - 1, kColumnCount - 1));
  }
}

int TargetTableModel::RowOf(int id) const {
  const auto it = std::find_if(rows_.begin(), rows_.end(),
                               [id](const TargetRow& r) { return r.target.id == id; });
  return it == rows_.end() ? -1 : static_cast<int>(it - rows_.begin());
}

int TargetTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int TargetTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant TargetTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const TargetRow& r = rows_[static_cast<size_t>(index.row())];
  const Target& t = r.target;
  switch (role) {
    case Qt::DisplayRole: {
      const QString text = CellText(r, index.column());
      if (index.column() == kState && marks_.suppressed.count(t.id)) {
        return tr("%1, alerts suppressed").arg(text);
      }
      return Provisional(t, index.column()) ? QStringLiteral("(%1)").arg(text) : text;
    }
    case Qt::ToolTipRole:
      if (Provisional(t, index.column()))
        return tr(
            "Provisional: the vector is not yet known well enough (no alarm is raised on it)");
      return {};
    case Qt::BackgroundRole:
    case Qt::ForegroundRole: {
      // Lit in the alert's colour while it flashes; text in that colour once acknowledged.
      const DisplayColors& colors = ColorsFor(CurrentPalette());
      const std::optional<QColor> alert = marks_.ColorOf(t.id, colors);
      if (!alert) {
        if (role == Qt::ForegroundRole && Provisional(t, index.column()))
          return QBrush(colors.target_acquiring);
        return {};
      }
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
      return index.column() == kState || index.column() == kSource || index.column() == kName
                 ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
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
        return tr(
            "Course over ground: true (T) while own heading is known, else clockwise from "
            "own heading");
      case kBearing:
        return tr("Bearing: true (T) while own heading is known, else clockwise from own heading");
      case kCpa:
        return tr("Closest point of approach");
      case kTcpa:
        return tr("Time to the closest point of approach (min:s); negative once passed");
      case kSource:
        return tr(
            "Camera, AIS, or both (fused); camera targets without an AIS partner are "
            "marked: the craft AIS and radar miss");
      case kName:
        return tr("AIS name and MMSI of the station");
      case kBcr:
        return tr("Bow crossing range: where it crosses our heading line ahead");
      case kBct:
        return tr("Time to the bow crossing (min:s)");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  static const char* const kHeaders[kColumnCount] = {
      QT_TR_NOOP("No."),   QT_TR_NOOP("State"),   QT_TR_NOOP("Source"),  QT_TR_NOOP("Name"),
      QT_TR_NOOP("Range"), QT_TR_NOOP("Range m"), QT_TR_NOOP("Bearing"), QT_TR_NOOP("Course"),
      QT_TR_NOOP("Speed"), QT_TR_NOOP("CPA"),     QT_TR_NOOP("TCPA"),    QT_TR_NOOP("BCR"),
      QT_TR_NOOP("BCT"),   QT_TR_NOOP("Conf.")};
  return section >= 0 && section < kColumnCount ? tr(kHeaders[section]) : QVariant();
}

}  // namespace lookout::gui
