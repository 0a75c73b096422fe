#pragma once

#include <QMouseEvent>
#include <QPointF>
#include <QtGlobal>

namespace lookout::gui {

// Where a mouse event happened in the widget: position() in Qt 6, localPos() in Qt 5 (each
// is missing or deprecated in the other).
inline QPointF MousePosition(const QMouseEvent* event) {
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  return event->position();
#else
  return event->localPos();
#endif
}

}  // namespace lookout::gui
