#include "gui/calibration/line_plot.h"

#include "gui/display_colors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>

namespace lookout::gui {
namespace {

// A tick step of 1, 2 or 5 times a power of ten giving about four intervals over `span`.
double NiceStep(double span) {
  const double raw = span / 4.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double k : {1.0, 2.0, 5.0}) {
    if (k * power >= raw) return k * power;
  }
  return 10.0 * power;
}

}  // namespace

LinePlot::LinePlot(QWidget* parent) : QWidget(parent) {}

void LinePlot::SetAxes(const QString& x_unit, const QString& y_unit, double x_step,
                       bool include_zero) {
  x_unit_ = x_unit;
  y_unit_ = y_unit;
  x_step_ = x_step > 0.0 ? x_step : 1.0;
  include_zero_ = include_zero;
  update();
}

void LinePlot::SetSeries(std::vector<Series> series) {
  series_ = std::move(series);
  update();
}

void LinePlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, true);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  painter.fillRect(rect(), palette().color(QPalette::Base));
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = include_zero_ ? 0.0 : min_x, max_y = include_zero_ ? 0.0 : -min_x;
  for (const Series& s : series_) {
    for (const QPointF& p : s.points) {
      if (!std::isfinite(p.y())) continue;
      min_x = std::min(min_x, p.x());
      max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y());
      max_y = std::max(max_y, p.y());
    }
  }
  if (!(max_x > min_x)) return;
  if (!(max_y > min_y)) {
    min_y -= 1.0;
    max_y += 1.0;
  }
  const double y_step = NiceStep(max_y - min_y);
  const double bottom = std::floor(min_y / y_step) * y_step;
  const double top = std::ceil(max_y / y_step) * y_step;
  const QFontMetrics fm = painter.fontMetrics();
  const auto y_text = [&](double y) {
    return QStringLiteral("%1 %2").arg(std::abs(y) < 1e-12 ? 0.0 : y, 0, 'g', 4).arg(y_unit_);
  };
  const double left_margin =
      std::max(fm.horizontalAdvance(y_text(top)), fm.horizontalAdvance(y_text(bottom))) + 8;
  const QString last_x = QStringLiteral("%1 %2").arg(max_x, 0, 'g', 3).arg(x_unit_);
  const QRectF plot(left_margin, fm.height(),
                    width() - left_margin - fm.horizontalAdvance(last_x) / 2.0 - 6,
                    height() - 3 * fm.height() - 4);
  const auto to_widget = [&](const QPointF& p) {
    return QPointF(
        plot.left() + plot.width() * (p.x() - min_x) / (max_x - min_x),
        plot.bottom() - plot.height() * (std::clamp(p.y(), bottom, top) - bottom) / (top - bottom));
  };
  const QColor text = palette().color(QPalette::Text);
  const QPen grid(colors.range_ring, 1.0);
  for (double y = bottom; y <= top + 0.5 * y_step; y += y_step) {
    const QPointF a = to_widget({min_x, y});
    painter.setPen(grid);
    painter.drawLine(a, to_widget({max_x, y}));
    painter.setPen(text);
    painter.drawText(QRectF(0, a.y() - fm.height() / 2.0, plot.left() - 4, fm.height()),
                     Qt::AlignRight | Qt::AlignVCenter, y_text(y));
  }
  for (double x = std::ceil(min_x / x_step_) * x_step_; x <= max_x + 1e-9; x += x_step_) {
    const QPointF a = to_widget({x, bottom});
    painter.setPen(grid);
    painter.drawLine(a, to_widget({x, top}));
    painter.setPen(text);
    painter.drawText(QRectF(a.x() - 40, plot.bottom() + 2, 80, fm.height()), Qt::AlignCenter,
                     QStringLiteral("%1 %2").arg(x, 0, 'g', 3).arg(x_unit_));
  }
  double legend_x = plot.left();
  for (const Series& s : series_) {
    QPainterPath path;
    bool first = true;
    for (const QPointF& p : s.points) {
      if (!std::isfinite(p.y())) continue;
      first ? path.moveTo(to_widget(p)) : path.lineTo(to_widget(p));
      first = false;
    }
    painter.setPen(QPen(s.color, 2.0, s.style));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(path);
    const double y = height() - fm.height() / 2.0 - 2;
    painter.drawLine(QPointF(legend_x, y), QPointF(legend_x + 24, y));
    painter.setPen(text);
    painter.drawText(QPointF(legend_x + 28, y + fm.ascent() / 2.0 - 1), s.name);
    legend_x += 36 + fm.horizontalAdvance(s.name);
  }
}

}  // namespace lookout::gui
