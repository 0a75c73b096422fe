#include "gui/alert_symbols.h"

#include "gui/alert_marks.h"

#include <cmath>

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QPolygonF>

namespace lookout::gui {
namespace {

// The priority's shape filling `box` (a square).
QPainterPath Shape(AlertPriority priority, const QRectF& box) {
  QPainterPath path;
  switch (priority) {
    case AlertPriority::kAlarm: {
      const double h = box.width() * std::sqrt(3.0) / 2.0;  // equilateral, apex up
      const double top = box.center().y() - h / 2.0;
      path.addPolygon(QPolygonF({QPointF(box.center().x(), top), QPointF(box.right(), top + h),
                                 QPointF(box.left(), top + h), QPointF(box.center().x(), top)}));
      break;
    }
    case AlertPriority::kWarning:
      path.addEllipse(box);
      break;
    case AlertPriority::kCaution:
      path.addRect(box.adjusted(box.width() * 0.06, box.width() * 0.06, -box.width() * 0.06,
                                -box.width() * 0.06));
      break;
  }
  return path;
}

// The exclamation mark, centred on `at`, `height` tall.
void PaintExclamation(QPainter& painter, const QPointF& at, double height, const QColor& color) {
  const double w = std::max(1.5, height * 0.22);
  painter.setPen(Qt::NoPen);
  painter.setBrush(color);
  painter.drawRoundedRect(QRectF(at.x() - w / 2, at.y() - height / 2, w, height * 0.62), w / 3,
                          w / 3);
  painter.drawEllipse(QRectF(at.x() - w / 2, at.y() + height / 2 - w, w, w));
}

void PaintTick(QPainter& painter, const QPointF& at, double size, const QColor& color) {
  painter.setPen(QPen(color, std::max(1.5, size * 0.18), Qt::SolidLine, Qt::RoundCap));
  painter.setBrush(Qt::NoBrush);
  painter.drawPolyline(
      QPolygonF({at + QPointF(-size * 0.4, 0.0), at + QPointF(-size * 0.1, size * 0.3),
                 at + QPointF(size * 0.45, -size * 0.35)}));
}

// A small loudspeaker crossed out, in the lower right corner of `box`.
void PaintSilenced(QPainter& painter, const QRectF& box, const DisplayColors& colors) {
  const double s = box.width() * 0.5;
  const QRectF b(box.right() - s, box.bottom() - s, s, s);
  painter.setPen(QPen(colors.alert_mark, std::max(1.0, s * 0.1)));
  painter.setBrush(colors.plan_background);
  painter.drawRect(b);
  painter.setBrush(colors.alert_mark);
  painter.setPen(Qt::NoPen);
  const double x = b.left() + s * 0.15, y = b.center().y();
  painter.drawPolygon(
      QPolygonF({QPointF(x, y - s * 0.12), QPointF(x + s * 0.18, y - s * 0.12),
                 QPointF(x + s * 0.42, y - s * 0.32), QPointF(x + s * 0.42, y + s * 0.32),
                 QPointF(x + s * 0.18, y + s * 0.12), QPointF(x, y + s * 0.12)}));
  painter.setPen(QPen(colors.alert_alarm, std::max(1.2, s * 0.12)));
  painter.drawLine(b.topRight() + QPointF(-s * 0.1, s * 0.1),
                   b.bottomLeft() + QPointF(s * 0.1, -s * 0.1));
}

}  // namespace

void PaintAlertSymbol(QPainter& painter, const QRectF& box, AlertPriority priority,
                      AlertState state, const DisplayColors& colors, bool lit) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  const QColor& fill = AlertColor(priority, colors);
  const QRectF square = [&box] {
    const double side = std::min(box.width(), box.height());
    QRectF s(0, 0, side, side);
    s.moveCenter(box.center());
    return s;
  }();
  const QPainterPath shape = Shape(priority, square.adjusted(1, 1, -1, -1));
  painter.setPen(QPen(fill, std::max(1.2, square.width() * 0.08)));
  painter.setBrush(lit ? QBrush(fill) : QBrush(Qt::NoBrush));
  painter.drawPath(shape);
  if (lit) {
    // The mark sits in the shape's body: a triangle's is low.
    const QPointF centre = priority == AlertPriority::kAlarm
                               ? square.center() + QPointF(0.0, square.height() * 0.1)
                               : square.center();
    const double height = square.height() * (priority == AlertPriority::kAlarm ? 0.46 : 0.56);
    if (state == AlertState::kRectifiedUnacknowledged) {
      PaintTick(painter, centre, height, colors.alert_mark);
    } else {
      PaintExclamation(painter, centre, height, colors.alert_mark);
    }
  }
  if (state == AlertState::kActiveSilenced) PaintSilenced(painter, square, colors);
  painter.restore();
}

QIcon AlertSymbolIcon(AlertPriority priority, AlertState state, const DisplayColors& colors,
                      bool lit, int size_px, double device_pixel_ratio) {
  const int device = static_cast<int>(std::lround(size_px * device_pixel_ratio));
  QPixmap pixmap(device, device);
  pixmap.setDevicePixelRatio(device_pixel_ratio);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  PaintAlertSymbol(painter, QRectF(0, 0, size_px, size_px), priority, state, colors, lit);
  painter.end();
  return QIcon(pixmap);
}

QString AlertPriorityText(AlertPriority priority) {
  switch (priority) {
    case AlertPriority::kAlarm:
      return QCoreApplication::translate("Alerts", "Alarm");
    case AlertPriority::kWarning:
      return QCoreApplication::translate("Alerts", "Warning");
    case AlertPriority::kCaution:
      break;
  }
  return QCoreApplication::translate("Alerts", "Caution");
}

QString AlertStateText(AlertState state) {
  switch (state) {
    case AlertState::kActiveUnacknowledged:
      return QCoreApplication::translate("Alerts", "unacknowledged");
    case AlertState::kActiveSilenced:
      return QCoreApplication::translate("Alerts", "silenced");
    case AlertState::kActiveAcknowledged:
      return QCoreApplication::translate("Alerts", "acknowledged");
    case AlertState::kRectifiedUnacknowledged:
      return QCoreApplication::translate("Alerts", "rectified, unacknowledged");
    case AlertState::kNormal:
      break;
  }
  return QCoreApplication::translate("Alerts", "normal");
}

}  // namespace lookout::gui
