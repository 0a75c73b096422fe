#pragma once

#include "core/track/target.h"
#include "gui/alert_marks.h"
#include "gui/target_rows.h"

#include <vector>

#include <QAbstractTableModel>

namespace lookout::gui {

// The tracked targets as table rows, one per target number, and the AIS stations the cameras
// do not see; updated in place frame by frame so that sorting (through a proxy) and the
// selection survive updates. Course, speed, CPA and TCPA show with their ± once the vector is
// valid; before, in parentheses and grey: provisional.
class TargetTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kNumber,
    kState,
    kSource,
    kName,
    kRangeNm,
    kRangeM,
    kBearing,
    kCourse,
    kSpeed,
    kCpa,
    kTcpa,
    kBcr,
    kBct,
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
  void SetTargets(const std::vector<Target>& targets) { SetRows(CameraRows(targets)); }
  void SetRows(const std::vector<TargetRow>& rows);
  const std::vector<TargetRow>& rows() const { return rows_; }
  // The camera targets among the rows (AIS-only stations left out), as of the last SetRows().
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
  std::vector<TargetRow> rows_;
  std::vector<Target> targets_;  // the camera targets of rows_
  TargetAlertMarks marks_;
};

}  // namespace lookout::gui
