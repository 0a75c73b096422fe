#pragma once

#include "core/track/target.h"

#include <vector>

#include <QTableView>

class QSortFilterProxyModel;

namespace lookout::gui {

class TargetSelection;
class TargetTableModel;

// The target list: sortable by any column, its selection tied to the shared TargetSelection;
// Del or the context menu cancels the selected target, the menu also all targets.
class TargetTable : public QTableView {
  Q_OBJECT

 public:
  TargetTable(TargetSelection* selection, QWidget* parent = nullptr);

  void SetTargets(const std::vector<Target>& targets);
  TargetTableModel* target_model() const { return model_; }

 signals:
  void CancelRequested(int id);
  void CancelAllRequested();

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  void ShowSelection(int id);  // selects the row of `id` (0: clears)
  int IdAt(const QModelIndex& proxy_index) const;

  TargetSelection* selection_;
  TargetTableModel* model_;
  QSortFilterProxyModel* proxy_;
};

}  // namespace lookout::gui
