#include "gui/media_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace lookout::gui {

QIcon MediaIcon(MediaGlyph glyph, const QColor& color) {
  constexpr int kSize = 48;
  QPixmap pixmap(kSize, kSize);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(color);
  const auto triangle = [&p](double left, double right) {  // pointing from left to right
    const QPointF points[] = {{left, 10.0}, {right, 24.0}, {left, 38.0}};
    p.drawPolygon(points, 3);
  };
  switch (glyph) {
    case MediaGlyph::kPlay:
      triangle(14.0, 38.0);
      break;
    case MediaGlyph::kPause:
      p.drawRoundedRect(QRectF(13.0, 10.0, 8.0, 28.0), 1.5, 1.5);
      p.drawRoundedRect(QRectF(27.0, 10.0, 8.0, 28.0), 1.5, 1.5);
      break;
    case MediaGlyph::kStepForward:
      triangle(10.0, 31.0);
      p.drawRoundedRect(QRectF(32.0, 10.0, 6.0, 28.0), 1.5, 1.5);
      break;
    case MediaGlyph::kStepBackward:
      triangle(38.0, 17.0);
      p.drawRoundedRect(QRectF(10.0, 10.0, 6.0, 28.0), 1.5, 1.5);
      break;
    case MediaGlyph::kLoop: {
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(color, 4.5, Qt::SolidLine, Qt::RoundCap));
      p.drawArc(QRectF(9.0, 11.0, 30.0, 26.0), 30 * 16, 300 * 16);
      p.setPen(Qt::NoPen);
      p.setBrush(color);
      const QPointF head[] = {{33.0, 6.0}, {43.0, 15.0}, {31.0, 19.0}};
      p.drawPolygon(head, 3);
      break;
    }
    case MediaGlyph::kRecord:
      p.drawEllipse(QRectF(11.0, 11.0, 26.0, 26.0));
      break;
    case MediaGlyph::kStop:
      p.drawRoundedRect(QRectF(12.0, 12.0, 24.0, 24.0), 2.0, 2.0);
      break;
  }
  p.end();
  QIcon icon(pixmap);
  QPixmap faded(kSize, kSize);
  faded.fill(Qt::transparent);
  QPainter fp(&faded);
  fp.setOpacity(0.35);
  fp.drawPixmap(0, 0, pixmap);
  fp.end();
  icon.addPixmap(faded, QIcon::Disabled);
  return icon;
}

}  // namespace lookout::gui
