#pragma once

#include "core/alert/alert.h"
#include "gui/display_colors.h"

#include <QIcon>
#include <QRectF>
#include <QString>

class QPainter;

namespace lookout::gui {

// The alert icons of IEC 62923-1 in outline: an alarm is a triangle, a warning a circle, a
// caution a square, each in its priority's colour with an exclamation mark; silenced adds a
// crossed-out loudspeaker, rectified-unacknowledged a tick in place of the mark. In the dark
// phase of a flash (`lit` false) only the outline is drawn, so the list does not jump.
void PaintAlertSymbol(QPainter& painter, const QRectF& box, AlertPriority priority,
                      AlertState state, const DisplayColors& colors, bool lit = true);
// The symbol as an icon of `size_px` (device-independent pixels) at `device_pixel_ratio`.
QIcon AlertSymbolIcon(AlertPriority priority, AlertState state, const DisplayColors& colors,
                      bool lit, int size_px, double device_pixel_ratio);

// What the officer reads: "Alarm", "Warning", "Caution"; "unacknowledged", "silenced",
// "acknowledged", "rectified, unacknowledged", "normal".
QString AlertPriorityText(AlertPriority priority);
QString AlertStateText(AlertState state);

}  // namespace lookout::gui
