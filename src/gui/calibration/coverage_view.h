#pragma once

#include <QWidget>
#include <opencv2/core.hpp>

namespace lookout::gui {

// Where board corners have been seen over the image (CornerCoverage): one cell per grid
// square, darker where empty, so the officer knows where to hold the board next.
class CoverageView : public QWidget {
  Q_OBJECT

 public:
  explicit CoverageView(QWidget* parent = nullptr);
  // Counts per cell (rows x cols of the grid) for an image of `image_size`.
  void SetCoverage(const cv::Mat1i& counts, cv::Size image_size);
  const cv::Mat1i& coverage() const { return counts_; }

  QSize sizeHint() const override { return {240, 160}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  cv::Mat1i counts_;
  cv::Size image_size_{3, 2};
};

}  // namespace lookout::gui
