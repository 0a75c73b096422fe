#pragma once

#include "core/track/target.h"
#include "gui/alert_marks.h"

#include <vector>

#include <QAbstractTableModel>

namespace lookout::gui {

// The tracked targets as table rows, one per target number; updated in place frame by frame
// so that sorting (through a proxy) and the selection survive updates.
class TargetTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kNumber,
    kState,
    kRangeNm,
    kRangeM,
    kBearing,
    kCourse,
    kSpeed,
    kCpa,
    kTcpa,
    kConfidence,
    kColumnCount
  };
  // Numeric value of a cell for sorting; unknown values sort last.
  static constexpr int kSortRole = Qt::UserRole;
  // The row's target number, in any column.
  static constexpr int kIdRole = Qt::UserRole + 1;

  using QAbstractTableModel::QAbstractTableModel;

  // Replaces the rows with `targets`: rows of numbers still present are updated, the others
  // removed, new numbers appended.
  void SetTargets(const std::vector<Target>& targets);
  const std::vector<Target>& targets() const { return targets_; }
  // The targets' alerts: a row whose alert is unacknowledged flashes in the alert's colour,
  // one acknowledged keeps its text in that colour; suppressed targets say so in State.
  void SetAlertMarks(const TargetAlertMarks& marks);
  const TargetAlertMarks& alert_marks() const { return marks_; }
  // Row of target `id`, or -1.
  int RowOf(int id) const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<Target> targets_;
  TargetAlertMarks marks_;
};

}  // namespace lookout::gui
