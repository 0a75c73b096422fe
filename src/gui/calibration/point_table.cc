#include "gui/calibration/point_table.h"

#include "gui/display_colors.h"
#include "gui/palette.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>

namespace lookout::gui {

void SetUpPointTable(QTableWidget* table) {
  table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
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
