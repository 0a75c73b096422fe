#include "gui/video_view.h"

#include "gui/mouse_position.h"
#include "gui/palette.h"

#include <algorithm>
#include <cmath>

#include <QEvent>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QWheelEvent>

namespace lookout::gui {
namespace {

constexpr double kGapPx = 6.0;  // between the two panes
constexpr double kMaxZoom = 16.0;
constexpr double kDragThresholdPx = 4.0;  // a press that moves less is a click

}  // namespace

VideoView::VideoView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMouseTracking(false);
  setFocusPolicy(Qt::ClickFocus);
}

void VideoView::SetFrame(std::shared_ptr<const DisplayFrame> frame) {
  frame_ = std::move(frame);
  update();
}

void VideoView::Clear() {
  frame_.reset();
  update();
}

void VideoView::SetPlaceholder(const QString& text) {
  if (text == placeholder_) return;
  placeholder_ = text;
  update();
}

void VideoView::SetLostNote(bool left, const QString& text) {
  if (lost_note_[left ? 0 : 1] == text) return;
  lost_note_[left ? 0 : 1] = text;
  update();
}

void VideoView::SetVideoLayout(VideoLayout layout) {
  layout_ = layout;
  update();
}

void VideoView::SetOverlays(const OverlaySwitches& switches) {
  overlays_ = switches;
  update();
}

void VideoView::SetLevelled(bool levelled) {
  levelled_ = levelled;
  update();
}

void VideoView::SetSelectedTarget(int id) {
  if (id == selected_id_) return;
  selected_id_ = id;
  update();
}

void VideoView::SetAlertMarks(const TargetAlertMarks& marks) {
  if (marks == alert_marks_) return;
  alert_marks_ = marks;
  update();
}

void VideoView::SetAcquireArmed(bool armed) {
  acquire_armed_ = armed;
  setCursor(armed ? Qt::CrossCursor : Qt::ArrowCursor);
}

void VideoView::ResetZoom() {
  zoom_ = 1.0;
  pan_ = QPointF();
  update();
}

QSize VideoView::sizeHint() const { return {1280, 480}; }

QSize VideoView::minimumSizeHint() const { return {320, 120}; }

std::vector<VideoView::Pane> VideoView::Panes() const {
  std::vector<Pane> panes;
  if (!frame_) return panes;
  const QRectF all(rect());
  std::vector<std::pair<bool, QRectF>> areas;
  if (layout_ == VideoLayout::kBoth) {
    const double half = (all.width() - kGapPx) / 2.0;
    areas = {{true, QRectF(0, 0, half, all.height())},
             {false, QRectF(all.width() - half, 0, half, all.height())}};
  } else {
    areas = {{layout_ == VideoLayout::kLeft, all}};
  }
  for (const auto& [left, area] : areas) {
    const QImage& image = left ? frame_->left : frame_->right;
    // A lost camera's pane (live, issue 8) takes the other image's size for its placeholder.
    const QSize size = image.isNull() ? (left ? frame_->right : frame_->left).size() : image.size();
    if (size.isEmpty() || area.isEmpty()) continue;
    // Fit the image into the pane, then zoom about the pane's centre and pan.
    const double fit = std::min(area.width() / size.width(), area.height() / size.height());
    QTransform t;
    t.translate(area.center().x() + pan_.x(), area.center().y() + pan_.y());
    t.scale(fit * zoom_, fit * zoom_);
    t.translate(-size.width() / 2.0, -size.height() / 2.0);
    // Levelled (Fig. 7-1b): turn the image about the sea-sky line's middle so the line lies
    // level, at the image's middle row, whatever the ship's roll and pitch.
    const std::optional<QLineF>& horizon = frame_->overlay.horizon[left ? 0 : 1];
    if (levelled_ && horizon && !image.isNull()) {
      const QPointF middle = horizon->pointAt(0.5);
      t.translate(middle.x(), size.height() / 2.0);
      t.rotate(horizon->angle());  // angle(): counter-clockwise on screen; rotate(): clockwise
      t.translate(-middle.x(), -middle.y());
    }
    panes.push_back({left, area, t, image.isNull(), size});
  }
  return panes;
}

std::optional<QPointF> VideoView::LeftImageToWidget(const QPointF& image_px) const {
  for (const Pane& pane : Panes()) {
    if (pane.left && !pane.lost) return pane.to_widget.map(image_px);
  }
  return std::nullopt;
}

std::optional<std::pair<VideoView::Pane, QPointF>> VideoView::Hit(const QPointF& pos) const {
  for (const Pane& pane : Panes()) {
    if (!pane.area.contains(pos)) continue;
    if (pane.lost) return std::nullopt;
    const QImage& image = pane.left ? frame_->left : frame_->right;
    const QPointF px = pane.to_widget.inverted().map(pos);
    if (px.x() < -0.5 || px.y() < -0.5 || px.x() > image.width() - 0.5 ||
        px.y() > image.height() - 0.5) {
      return std::nullopt;
    }
    return std::make_pair(pane, px);
  }
  return std::nullopt;
}

void VideoView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  painter.fillRect(rect(), colors.video_surround);
  const std::vector<Pane> panes = Panes();
  if (panes.empty()) {
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  for (const Pane& pane : panes) {
    const QImage& image = pane.left ? frame_->left : frame_->right;
    const QRectF shown = pane.to_widget.mapRect(QRectF(QPointF(-0.5, -0.5), pane.size)) & pane.area;
    if (pane.lost) {
      PaintLost(painter, shown, pane.left, colors);
      continue;
    }
    painter.save();
    painter.setClipRect(pane.area);
    painter.setTransform(pane.to_widget);
    painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 3.0);
    painter.setOpacity(colors.video_brightness);  // over the dark surround: dimmed
    painter.drawImage(QPointF(-0.5, -0.5), image);
    painter.restore();
    PaintOverlays(painter, {pane.left, pane.to_widget, pane.area}, *frame_, overlays_, selected_id_,
                  colors, alert_marks_);

    // Caption in the pane's top-left corner.
    const QString caption = pane.left ? tr("LEFT") : tr("RIGHT");
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QRect box = painter.fontMetrics().boundingRect(caption).adjusted(-6, -3, 6, 3);
    // At the image's top-left corner, or the pane's when zoomed past it.
    const QRect placed(shown.topLeft().toPoint() + QPoint(6, 6), box.size());
    painter.fillRect(placed, colors.label_background);
    painter.setPen(colors.label_text);
    painter.drawText(placed, Qt::AlignCenter, caption);
    painter.setFont(this->font());
  }
}

void VideoView::PaintLost(QPainter& painter, const QRectF& shown, bool left,
                          const DisplayColors& colors) const {
  painter.save();
  painter.fillRect(shown, colors.video_surround);
  painter.setPen(QPen(colors.target_lost, 2.0, Qt::DashLine));
  painter.drawRect(shown.adjusted(1, 1, -1, -1));
  QFont font = painter.font();
  font.setBold(true);
  font.setPointSizeF(font.pointSizeF() * 1.6);
  painter.setFont(font);
  painter.setPen(colors.target_lost);
  const QRectF upper(shown.left(), shown.top(), shown.width(), shown.height() / 2.0);
  painter.drawText(upper.adjusted(12, 0, -12, -6), Qt::AlignHCenter | Qt::AlignBottom,
                   left ? tr("LEFT CAMERA LOST") : tr("RIGHT CAMERA LOST"));
  painter.setFont(this->font());
  const QRectF lower(shown.left(), upper.bottom(), shown.width(), shown.height() / 2.0);
  painter.drawText(lower.adjusted(16, 6, -16, -8),
                   Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, lost_note_[left ? 0 : 1]);
  painter.restore();
}

void VideoView::wheelEvent(QWheelEvent* event) {
  if (!frame_) return;
  const double steps = event->angleDelta().y() / 120.0;
  const double new_zoom = std::clamp(zoom_ * std::pow(1.25, steps), 1.0, kMaxZoom);
  // Keep the image point under the cursor where it is.
  const QPointF pos = event->position();
  for (const Pane& pane : Panes()) {
    if (!pane.area.contains(pos)) continue;
    const QPointF from_centre = pos - pane.area.center() - pan_;
    pan_ = pos - pane.area.center() - from_centre * (new_zoom / zoom_);
  }
  zoom_ = new_zoom;
  if (zoom_ == 1.0) pan_ = QPointF();
  update();
  event->accept();
}

void VideoView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    press_pos_ = MousePosition(event);
    last_drag_pos_ = MousePosition(event);
    dragging_ = event->button() == Qt::MiddleButton;
  }
}

void VideoView::mouseMoveEvent(QMouseEvent* event) {
  if (!press_pos_) return;
  const QPointF pos = MousePosition(event);
  if (!dragging_ && (pos - *press_pos_).manhattanLength() > kDragThresholdPx) {
    dragging_ = zoom_ > 1.0;  // nothing to pan at the fitted size
  }
  if (dragging_) {
    pan_ += pos - last_drag_pos_;
    update();
  }
  last_drag_pos_ = pos;
}

void VideoView::mouseReleaseEvent(QMouseEvent* event) {
  if (!press_pos_) return;
  const QPointF pos = MousePosition(event);
  const bool was_click = !dragging_ && event->button() == Qt::LeftButton &&
                         (pos - *press_pos_).manhattanLength() <= kDragThresholdPx;
  press_pos_.reset();
  dragging_ = false;
  if (was_click) Click(pos, event->modifiers());
}

void VideoView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) ResetZoom();
}

void VideoView::Click(const QPointF& pos, Qt::KeyboardModifiers modifiers) {
  const auto hit = Hit(pos);
  if (!hit || !hit->first.left) return;
  const QPointF px = hit->second;
  if (acquire_armed_ || (modifiers & Qt::ShiftModifier)) {
    emit AcquireRequested(px);
    return;
  }
  int id = 0;
  if (frame_->result) {
    for (const Target& t : frame_->result->targets) {
      if (px.x() >= t.u_min_px - 4 && px.x() <= t.u_max_px + 4 && px.y() >= t.v_min_px - 4 &&
          px.y() <= t.v_max_px + 4) {
        id = t.id;
        break;
      }
    }
  }
  emit TargetClicked(id);
}

void VideoView::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange) update();
}

}  // namespace lookout::gui
