#pragma once

#include <QImage>
#include <QWidget>

namespace lookout::gui {

// Shows a left and a right image side by side, each scaled to fit its half with its aspect
// ratio kept. A stand-in for the overlay display that comes with the pipeline.
class StereoView : public QWidget {
  Q_OBJECT

 public:
  explicit StereoView(QWidget* parent = nullptr);

  // Replaces both images (implicitly shared, no copy) and schedules a repaint.
  void SetImages(const QImage& left, const QImage& right);
  void Clear();
  // Text shown while there are no images.
  void SetPlaceholder(const QString& text);

  const QImage& left_image() const { return left_; }
  const QImage& right_image() const { return right_; }
  // Where each image was last drawn, in widget coordinates (empty before the first paint).
  QRect left_rect() const { return left_rect_; }
  QRect right_rect() const { return right_rect_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage left_, right_;
  QRect left_rect_, right_rect_;
  QString placeholder_;
};

}  // namespace lookout::gui
