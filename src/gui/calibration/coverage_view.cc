#include "gui/calibration/coverage_view.h"

#include "gui/display_colors.h"

#include <algorithm>

#include <QPainter>

namespace lookout::gui {

CoverageView::CoverageView(QWidget* parent) : QWidget(parent) {
  QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
  setMinimumSize(160, 100);
}

void CoverageView::SetCoverage(const cv::Mat1i& counts, cv::Size image_size) {
  counts_ = counts.clone();
  if (image_size.area() > 0) image_size_ = image_size;
  updateGeometry();
  update();
}

int CoverageView::heightForWidth(int width) const {
  return width * image_size_.height / std::max(1, image_size_.width);
}

void CoverageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const double scale = std::min(width() / static_cast<double>(image_size_.width),
                                height() / static_cast<double>(image_size_.height));
  const QRectF area(0, 0, scale * image_size_.width, scale * image_size_.height);
  painter.fillRect(area, colors.video_surround);
  if (counts_.empty()) return;
  int most = 1;
  for (int r = 0; r < counts_.rows; ++r)
    for (int c = 0; c < counts_.cols; ++c) most = std::max(most, counts_(r, c));
  const double cw = area.width() / counts_.cols, ch = area.height() / counts_.rows;
  for (int r = 0; r < counts_.rows; ++r) {
    for (int c = 0; c < counts_.cols; ++c) {
      const QRectF cell(c * cw, r * ch, cw, ch);
      const int n = counts_(r, c);
      if (n > 0) {
        QColor fill = colors.target;
        fill.setAlphaF(0.25 + 0.75 * n / most);
        painter.fillRect(cell.adjusted(1, 1, -1, -1), fill);
      } else {
        QColor empty = colors.target_lost;
        empty.setAlphaF(0.25);
        painter.fillRect(cell.adjusted(1, 1, -1, -1), empty);
      }
    }
  }
  painter.setPen(QPen(colors.range_ring, 1.0));
  painter.drawRect(area.adjusted(0, 0, -1, -1));
}

}  // namespace lookout::gui
