#pragma once

#include "gui/display_colors.h"
#include "gui/display_frame.h"
#include "gui/video_overlays.h"

#include <memory>
#include <optional>

#include <QPointF>
#include <QTransform>
#include <QWidget>

class QPainter;

namespace lookout::gui {

// Which camera images the video view shows.
enum class VideoLayout { kBoth, kLeft, kRight };

// The camera images with their overlays. Both panes zoom and pan together (wheel at the
// cursor, drag, double-click to fit). A click on a target box in the left image selects it;
// with acquisition armed (or Shift held), a click there asks for a manual target instead.
class VideoView : public QWidget {
  Q_OBJECT

 public:
  explicit VideoView(QWidget* parent = nullptr);

  // Shows `frame` at the next repaint; frames are implicitly shared, nothing is copied.
  void SetFrame(std::shared_ptr<const DisplayFrame> frame);
  void Clear();
  // Text shown while there is no frame.
  void SetPlaceholder(const QString& text);
  // What is known about a lost camera (since when, why, the next retry), shown in its pane
  // under "LEFT/RIGHT CAMERA LOST" while frames come without its image (live, issue 8).
  void SetLostNote(bool left, const QString& text);

  void SetVideoLayout(VideoLayout layout);
  VideoLayout video_layout() const { return layout_; }
  void SetOverlays(const OverlaySwitches& switches);
  const OverlaySwitches& overlays() const { return overlays_; }
  void SetSelectedTarget(int id);
  // The targets' alerts, drawn over their boxes (flashing, the alert's colour).
  void SetAlertMarks(const TargetAlertMarks& marks);
  const TargetAlertMarks& alert_marks() const { return alert_marks_; }
  // Show each image turned so that its sea-sky line is level at a fixed row (Fig. 7-1b).
  void SetLevelled(bool levelled);
  bool levelled() const { return levelled_; }
  // The next click in the left image acquires a manual target.
  void SetAcquireArmed(bool armed);
  bool acquire_armed() const { return acquire_armed_; }
  void ResetZoom();
  double zoom() const { return zoom_; }

  const DisplayFrame* frame() const { return frame_.get(); }
  // Where a left-image pixel is on screen, when the left image is shown.
  std::optional<QPointF> LeftImageToWidget(const QPointF& image_px) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  // A click in the left image: the target hit, or 0 for none.
  void TargetClicked(int id);
  void AcquireRequested(const QPointF& left_px);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  struct Pane {
    bool left = true;
    QRectF area;           // widget coordinates
    QTransform to_widget;  // image pixels -> widget
    bool lost = false;     // no image: that camera is lost (the other's size is used)
    QSize size;            // image pixels
  };
  std::vector<Pane> Panes() const;
  // The pane under `pos` and the image pixel there.
  std::optional<std::pair<Pane, QPointF>> Hit(const QPointF& pos) const;
  void Click(const QPointF& pos, Qt::KeyboardModifiers modifiers);
  // A lost camera's pane: its place kept, with a clear notice (the other camera goes on).
  void PaintLost(QPainter& painter, const QRectF& shown, bool left,
                 const DisplayColors& colors) const;

  std::shared_ptr<const DisplayFrame> frame_;
  QString placeholder_;
  QString lost_note_[2];  // by side
  VideoLayout layout_ = VideoLayout::kBoth;
  OverlaySwitches overlays_;
  int selected_id_ = 0;
  TargetAlertMarks alert_marks_;
  bool acquire_armed_ = false;
  bool levelled_ = false;
  double zoom_ = 1.0;
  QPointF pan_;  // widget pixels, the same for both panes
  std::optional<QPointF> press_pos_;
  QPointF last_drag_pos_;
  bool dragging_ = false;
};

}  // namespace lookout::gui
