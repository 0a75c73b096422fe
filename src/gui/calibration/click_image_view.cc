#include "gui/calibration/click_image_view.h"

#include "gui/display_colors.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

namespace lookout::gui {

ClickImageView::ClickImageView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);  // the magnifier follows the cursor without a button held
  setCursor(Qt::CrossCursor);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ClickImageView::SetImage(const QImage& image) {
  image_ = image;
  update();
}

void ClickImageView::SetMarks(std::vector<Mark> marks) {
  marks_ = std::move(marks);
  update();
}

void ClickImageView::SetPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

double ClickImageView::Scale() const {
  if (image_.isNull()) return 1.0;
  return std::min(width() / static_cast<double>(image_.width()),
                  height() / static_cast<double>(image_.height()));
}

QPointF ClickImageView::Offset() const {
  const double s = Scale();
  return {(width() - s * image_.width()) / 2.0, (height() - s * image_.height()) / 2.0};
}

QPointF ClickImageView::ImageToWidget(const QPointF& image_px) const {
  // Pixel centres at integers: the image spans [-0.5, W - 0.5].
  return Offset() + Scale() * (image_px + QPointF(0.5, 0.5));
}

std::optional<QPointF> ClickImageView::WidgetToImage(const QPointF& widget_px) const {
  if (image_.isNull()) return std::nullopt;
  const QPointF px = (widget_px - Offset()) / Scale() - QPointF(0.5, 0.5);
  if (px.x() < -0.5 || px.y() < -0.5 || px.x() > image_.width() - 0.5 ||
      px.y() > image_.height() - 0.5) {
    return std::nullopt;
  }
  return px;
}

void ClickImageView::ShowMagnifierAt(std::optional<QPointF> image_px) {
  magnifier_at_ = image_px;
  update();
}

void ClickImageView::ClickImagePixel(const QPointF& image_px) {
  if (clickable_) emit ImageClicked(image_px);
}

void ClickImageView::mouseMoveEvent(QMouseEvent* event) {
  ShowMagnifierAt(WidgetToImage(event->localPos()));
}

void ClickImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (const auto px = WidgetToImage(event->localPos())) ClickImagePixel(*px);
}

void ClickImageView::leaveEvent(QEvent* event) {
  ShowMagnifierAt(std::nullopt);
  QWidget::leaveEvent(event);
}

void ClickImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  painter.fillRect(rect(), colors.video_surround);
  if (image_.isNull()) {
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  const double s = Scale();
  const QRectF target(Offset(), QSizeF(s * image_.width(), s * image_.height()));
  painter.setRenderHint(QPainter::SmoothPixmapTransform, s < 1.0);
  painter.drawImage(target, image_);
  // Dimmed as the video is: a bright image would spoil a dark-adapted eye at night.
  if (colors.video_brightness < 1.0) {
    painter.fillRect(target,
                     QColor(0, 0, 0, static_cast<int>(255 * (1.0 - colors.video_brightness))));
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  DrawMarks(
      painter, [this](const QPointF& p) { return ImageToWidget(p); }, true);
  if (magnifier_at_) DrawMagnifier(painter);
}

void ClickImageView::DrawMarks(QPainter& painter,
                               const std::function<QPointF(const QPointF&)>& to_widget,
                               bool labels) const {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  QFont small = painter.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  for (const Mark& mark : marks_) {
    const QPointF c = to_widget(mark.image_px);
    painter.setPen(QPen(mark.color, 1.5));
    painter.setBrush(Qt::NoBrush);
    if (mark.line_to) painter.drawLine(c, to_widget(*mark.line_to));
    switch (mark.shape) {
      case Mark::Shape::kDot:
        painter.setPen(Qt::NoPen);
        painter.setBrush(mark.color);
        painter.drawEllipse(c, 2.5, 2.5);
        break;
      case Mark::Shape::kCross:
        painter.drawLine(c - QPointF(7, 0), c - QPointF(2, 0));
        painter.drawLine(c + QPointF(2, 0), c + QPointF(7, 0));
        painter.drawLine(c - QPointF(0, 7), c - QPointF(0, 2));
        painter.drawLine(c + QPointF(0, 2), c + QPointF(0, 7));
        break;
      case Mark::Shape::kCircle:
        painter.drawEllipse(c, 6.0, 6.0);
        break;
      case Mark::Shape::kSquare:
        painter.drawRect(QRectF(c - QPointF(6, 6), QSizeF(12, 12)));
        break;
    }
    if (labels && !mark.label.isEmpty()) {
      const QRectF box = painter.fontMetrics().boundingRect(mark.label).adjusted(-3, -1, 3, 1);
      const QRectF at = box.translated(c + QPointF(9, -9) - box.bottomLeft());
      painter.fillRect(at, colors.label_background);
      painter.setPen(colors.label_text);
      painter.drawText(at, Qt::AlignCenter, mark.label);
    }
  }
}

void ClickImageView::DrawMagnifier(QPainter& painter) const {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const QPointF at = *magnifier_at_;
  const double half_image_px = kMagnifierSidePx / (2.0 * kMagnifierZoom);
  // Opposite the cursor, so the inset never hides what is being pointed at.
  const QPointF cursor = ImageToWidget(at);
  const double x = cursor.x() < width() / 2.0 ? width() - kMagnifierSidePx - 8 : 8;
  const QRectF inset(x, 8, kMagnifierSidePx, kMagnifierSidePx);
  const QPointF centre = inset.center();
  const auto to_inset = [&](const QPointF& p) { return centre + kMagnifierZoom * (p - at); };

  painter.save();
  painter.setClipRect(inset);
  painter.fillRect(inset, colors.video_surround);
  // Nearest-neighbour: the officer sees the real pixels, not an interpolation.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  const QRectF source(at.x() + 0.5 - half_image_px, at.y() + 0.5 - half_image_px, 2 * half_image_px,
                      2 * half_image_px);
  painter.drawImage(inset, image_, source);
  if (colors.video_brightness < 1.0) {
    painter.fillRect(inset,
                     QColor(0, 0, 0, static_cast<int>(255 * (1.0 - colors.video_brightness))));
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  DrawMarks(painter, to_inset, false);
  painter.setPen(QPen(colors.horizon, 1.0));
  painter.drawLine(QPointF(inset.left(), centre.y()), QPointF(centre.x() - 5, centre.y()));
  painter.drawLine(QPointF(centre.x() + 5, centre.y()), QPointF(inset.right(), centre.y()));
  painter.drawLine(QPointF(centre.x(), inset.top()), QPointF(centre.x(), centre.y() - 5));
  painter.drawLine(QPointF(centre.x(), centre.y() + 5), QPointF(centre.x(), inset.bottom()));
  painter.restore();
  painter.setPen(QPen(palette().color(QPalette::Highlight), 2.0));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(inset);
  const QString text = QStringLiteral("%1, %2 px").arg(at.x(), 0, 'f', 1).arg(at.y(), 0, 'f', 1);
  const QRectF label(inset.left(), inset.bottom() + 2, inset.width(),
                     painter.fontMetrics().height() + 4);
  painter.fillRect(label, colors.label_background);
  painter.setPen(colors.label_text);
  painter.drawText(label, Qt::AlignCenter, text);
}

}  // namespace lookout::gui
