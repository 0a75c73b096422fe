#include "gui/target_table.h"

#include "gui/target_selection.h"
#include "gui/target_table_model.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMenu>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>

namespace lookout::gui {

TargetTable::TargetTable(TargetSelection* selection, QWidget* parent)
    : QTableView(parent),
      selection_(selection),
      model_(new TargetTableModel(this)),
      proxy_(new QSortFilterProxyModel(this)) {
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(TargetTableModel::kSortRole);
  proxy_->setDynamicSortFilter(true);  // keeps the order while values change
  setModel(proxy_);
  setSortingEnabled(true);
  sortByColumn(TargetTableModel::kNumber, Qt::AscendingOrder);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(true);
  setWordWrap(false);
  verticalHeader()->setVisible(false);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(false);
  setMinimumHeight(fontMetrics().height() * 6);

  connect(selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    // Rows removed by an update move the table's selection by themselves: only the
    // officer's choices count.
    if (updating_) return;
    const QModelIndexList rows = selectionModel()->selectedRows();
    if (rows.isEmpty()) return;
    selection_->Select(IdAt(rows.front()));
  });
  connect(selection_, &TargetSelection::Changed, this, &TargetTable::ShowSelection);
}

void TargetTable::SetTargets(const std::vector<Target>& targets) { SetRows(CameraRows(targets)); }

void TargetTable::SetRows(const std::vector<TargetRow>& rows) {
  updating_ = true;
  model_->SetRows(rows);
  updating_ = false;
  // The shared selection stays while its target is away (it may be back next frame).
  ShowSelection(selection_->selected_id());
}

void TargetTable::SetAlertMarks(const TargetAlertMarks& marks) { model_->SetAlertMarks(marks); }

int TargetTable::IdAt(const QModelIndex& proxy_index) const {
  return proxy_index.isValid() ? proxy_index.data(TargetTableModel::kIdRole).toInt() : 0;
}

void TargetTable::ShowSelection(int id) {
  const int row = model_->RowOf(id);
  const QModelIndexList current = selectionModel()->selectedRows();
  if (!current.isEmpty() && IdAt(current.front()) == id) return;
  const QSignalBlocker blocker(selectionModel());  // showing is not selecting
  if (row < 0) {
    selectionModel()->clearSelection();
  } else {
    const QModelIndex index = proxy_->mapFromSource(model_->index(row, 0));
    selectionModel()->select(index,
                             QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    selectionModel()->setCurrentIndex(index, QItemSelectionModel::NoUpdate);
  }
  viewport()->update();
}

void TargetTable::contextMenuEvent(QContextMenuEvent* event) {
  const int id = IdAt(indexAt(viewport()->mapFromGlobal(event->globalPos())));
  if (id > 0) selection_->Select(id);
  QMenu menu(this);
  QAction* cancel_one = menu.addAction(tr("Cancel target %1").arg(id));
  cancel_one->setShortcut(Qt::Key_Delete);
  cancel_one->setEnabled(id > 0);
  QAction* cancel_all = menu.addAction(tr("Cancel all targets"));
  cancel_all->setEnabled(model_->rowCount() > 0);
  menu.addSeparator();
  const bool suppressed = model_->alert_marks().suppressed.count(id) > 0;
  QAction* suppress = menu.addAction(suppressed ? tr("Allow alerts for target %1").arg(id)
                                                : tr("Suppress alerts for target %1").arg(id));
  suppress->setEnabled(id > 0);
  suppress->setStatusTip(
      tr("A suppressed target raises no CPA, guard zone or lost alert until "
         "its number is dropped"));
  QAction* chosen = menu.exec(event->globalPos());
  if (chosen == cancel_one) emit CancelRequested(id);
  if (chosen == cancel_all) emit CancelAllRequested();
  if (chosen == suppress) emit SuppressAlertsRequested(id, !suppressed);
}

}  // namespace lookout::gui
