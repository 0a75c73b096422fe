#include "gui/calibration/point_table.h"

#include "gui/display_colors.h"
#include "gui/palette.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>

namespace lookout::gui {

QTableWidget* MakePointTable(const QStringList& headers, int min_width_px, QWidget* parent) {
  auto* table = new QTableWidget(0, headers.size(), parent);
  table->setHorizontalHeaderLabels(headers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->verticalHeader()->setVisible(false);
  table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->setMinimumWidth(min_width_px);
  return table;
}

void ShowPageMessage(QLabel* label, const QString& text, bool error) {
  label->setText(text);
  QPalette p = label->palette();
  const QWidget* around = label->parentWidget() ? label->parentWidget() : label;
  p.setColor(QPalette::WindowText, error ? ColorsFor(CurrentPalette()).target_lost
                                         : around->palette().color(QPalette::WindowText));
  label->setPalette(p);
}

}  // namespace lookout::gui
