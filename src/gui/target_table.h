#pragma once

#include "core/track/target.h"
#include "gui/alert_marks.h"
#include "gui/target_rows.h"

#include <vector>

#include <QTableView>

class QSortFilterProxyModel;

namespace lookout::gui {

class TargetSelection;
class TargetTableModel;

// The target list: sortable by any column, its selection tied to the shared TargetSelection;
// the context menu cancels one target or all (the window's Del does the selected one) and
// suppresses or allows one target's alerts.
class TargetTable : public QTableView {
  Q_OBJECT

 public:
  TargetTable(TargetSelection* selection, QWidget* parent = nullptr);

  void SetTargets(const std::vector<Target>& targets);
  // The frame's rows: its targets with their AIS identities, and the AIS-only stations.
  void SetRows(const std::vector<TargetRow>& rows);
  void SetAlertMarks(const TargetAlertMarks& marks);
  TargetTableModel* target_model() const { return model_; }

 signals:
  void CancelRequested(int id);
  void CancelAllRequested();
  // "Suppress alerts" (true) or "Allow alerts" (false) for target `id`.
  void SuppressAlertsRequested(int id, bool suppress);

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  void ShowSelection(int id);  // selects the row of `id` (0: clears)
  int IdAt(const QModelIndex& proxy_index) const;

  TargetSelection* selection_;
  TargetTableModel* model_;
  QSortFilterProxyModel* proxy_;
  bool updating_ = false;
};

}  // namespace lookout::gui
