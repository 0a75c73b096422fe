#pragma once

#include <vector>

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>

namespace lookout::gui {

// A small line plot for the wizards' result pages (expected range error over range, each
// camera's φ over frames): grid, axis labels with units, a legend; colours from the caller.
class LinePlot : public QWidget {
  Q_OBJECT

 public:
  struct Series {
    QString name;
    QColor color;
    std::vector<QPointF> points;  // non-finite y values are left out
    // Dashes tell series apart where the night palette leaves little hue to do it.
    Qt::PenStyle style = Qt::SolidLine;
  };
  explicit LinePlot(QWidget* parent = nullptr);
  // Units shown on the axes' numbers ("NM", "m"); x grid every x_step; with include_zero the
  // y axis starts at 0 (errors), else it spans the data (angles).
  void SetAxes(const QString& x_unit, const QString& y_unit, double x_step, bool include_zero);
  void SetSeries(std::vector<Series> series);
  const std::vector<Series>& series() const { return series_; }

  QSize sizeHint() const override { return {420, 220}; }
  QSize minimumSizeHint() const override { return {260, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<Series> series_;
  QString x_unit_, y_unit_;
  double x_step_ = 1.0;
  bool include_zero_ = true;
};

}  // namespace lookout::gui
