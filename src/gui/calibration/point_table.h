#pragma once

#include <QString>

class QLabel;
class QTableWidget;

namespace lookout::gui {

// The table of named points the surveyed-points and hull-points pages share: their forms give
// the columns and select a row whole, one at a time; this makes rows as high as the text and
// columns as wide as their contents.
void SetUpPointTable(QTableWidget* table);

// A page's one-line message, in the palette's alarm colour when it reports an error.
void ShowPageMessage(QLabel* label, const QString& text, bool error);

}  // namespace lookout::gui
