#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>

class QPainter;

namespace lookout::gui {

// A calibration image to look at and click points in: fitted to the widget, marks drawn over
// it, and a magnifier (a zoomed inset of the pixels around the cursor with a cross-hair) so a
// click lands on the intended pixel of a large image shown small. Pixel centres are at integer
// coordinates, as everywhere in Lookout.
class ClickImageView : public QWidget {
  Q_OBJECT

 public:
  struct Mark {
    enum class Shape { kDot, kCross, kCircle, kSquare };
    QPointF image_px;
    QColor color;
    Shape shape = Shape::kCross;
    QString label;                   // drawn beside the mark; empty: none
    std::optional<QPointF> line_to;  // e.g. the reprojection of a clicked point
  };

  explicit ClickImageView(QWidget* parent = nullptr);

  void SetImage(const QImage& image);
  const QImage& image() const { return image_; }
  void SetMarks(std::vector<Mark> marks);
  const std::vector<Mark>& marks() const { return marks_; }
  // Text shown while there is no image.
  void SetPlaceholder(const QString& text);
  // Clicks emit ImageClicked() only when enabled (a list of views is only looked at).
  void SetClickable(bool clickable) { clickable_ = clickable; }

  std::optional<QPointF> WidgetToImage(const QPointF& widget_px) const;
  QPointF ImageToWidget(const QPointF& image_px) const;
  // The magnifier centred on an image pixel (the mouse moves it); nullopt hides it.
  void ShowMagnifierAt(std::optional<QPointF> image_px);
  std::optional<QPointF> magnifier_at() const { return magnifier_at_; }
  // What a left click on that image pixel does (tests drive the pages with it).
  void ClickImagePixel(const QPointF& image_px);

  QSize sizeHint() const override { return {900, 600}; }
  QSize minimumSizeHint() const override { return {320, 220}; }

  static constexpr int kMagnifierSidePx = 180;
  static constexpr double kMagnifierZoom = 8.0;

 signals:
  void ImageClicked(const QPointF& image_px);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // Image pixels -> widget: scale and offset of the fitted image.
  double Scale() const;
  QPointF Offset() const;
  void DrawMarks(QPainter& painter, const std::function<QPointF(const QPointF&)>& to_widget,
                 bool labels) const;
  void DrawMagnifier(QPainter& painter) const;

  QImage image_;
  std::vector<Mark> marks_;
  QString placeholder_;
  bool clickable_ = true;
  std::optional<QPointF> magnifier_at_;
};

}  // namespace lookout::gui
