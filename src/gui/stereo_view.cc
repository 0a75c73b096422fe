#include "gui/stereo_view.h"

#include <QPaintEvent>
#include <QPainter>

namespace lookout::gui {
namespace {

constexpr int kGapPx = 6;  // between the two images
const QColor kSurround(0x0e, 0x14, 0x1c);

// The largest rectangle of `image`'s aspect ratio inside `area`, centred.
QRect FitRect(const QSize& image, const QRect& area) {
  if (image.isEmpty() || area.isEmpty()) return {};
  const QSize scaled = image.scaled(area.size(), Qt::KeepAspectRatio);
  const QPoint top_left(area.x() + (area.width() - scaled.width()) / 2,
                        area.y() + (area.height() - scaled.height()) / 2);
  return QRect(top_left, scaled);
}

}  // namespace

StereoView::StereoView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void StereoView::SetImages(const QImage& left, const QImage& right) {
  left_ = left;
  right_ = right;
  update();
}

void StereoView::Clear() {
  left_ = QImage();
  right_ = QImage();
  left_rect_ = right_rect_ = QRect();
  update();
}

void StereoView::SetPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

QSize StereoView::sizeHint() const { return {1280, 480}; }

QSize StereoView::minimumSizeHint() const { return {320, 120}; }

void StereoView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  // A dark surround in every palette: it does not compete with the images.
  painter.fillRect(rect(), kSurround);
  if (left_.isNull() && right_.isNull()) {
    left_rect_ = right_rect_ = QRect();
    painter.setPen(QColor(0x9a, 0xa8, 0xb8));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  const int half_width = (width() - kGapPx) / 2;
  const QRect left_area(0, 0, half_width, height());
  const QRect right_area(width() - half_width, 0, half_width, height());
  left_rect_ = FitRect(left_.size(), left_area);
  right_rect_ = FitRect(right_.size(), right_area);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  if (!left_rect_.isEmpty()) painter.drawImage(left_rect_, left_);
  if (!right_rect_.isEmpty()) painter.drawImage(right_rect_, right_);

  // Small captions in the top-left corner of each image.
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  const auto caption = [&painter](const QRect& image_rect, const QString& text) {
    if (image_rect.isEmpty()) return;
    const QRect box = painter.fontMetrics().boundingRect(text).adjusted(-6, -3, 6, 3);
    const QRect placed(image_rect.topLeft() + QPoint(6, 6), box.size());
    painter.fillRect(placed, QColor(0, 0, 0, 140));
    painter.setPen(Qt::white);
    painter.drawText(placed, Qt::AlignCenter, text);
  };
  caption(left_rect_, tr("LEFT"));
  caption(right_rect_, tr("RIGHT"));
}

}  // namespace lookout::gui
