#pragma once

#include <QString>
#include <QStringList>

class QLabel;
class QTableWidget;
class QWidget;

namespace lookout::gui {

// The table of named points the surveyed-points and hull-points pages share: one row per
// point, selected whole, one at a time, rows as high as the text.
QTableWidget* MakePointTable(const QStringList& headers, int min_width_px, QWidget* parent);

// A page's one-line message, in the palette's alarm colour when it reports an error.
void ShowPageMessage(QLabel* label, const QString& text, bool error);

}  // namespace lookout::gui
