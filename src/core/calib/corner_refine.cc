#include "core/calib/corner_refine.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace lookout {

std::optional<Eigen::Vector2d> RefineCorner(const cv::Mat& image, const Eigen::Vector2d& click_px,
                                            const CornerRefineOptions& options) {
  if (image.empty() || !click_px.allFinite()) return std::nullopt;
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else
    gray = image;
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U, gray.depth() == CV_16U ? 1.0 / 256 : 1.0);
  const int w = options.half_window_px;
  const cv::Rect inside(w + 1, w + 1, gray.cols - 2 * w - 2, gray.rows - 2 * w - 2);
  const cv::Point2f start(static_cast<float>(click_px.x()), static_cast<float>(click_px.y()));
  if (!inside.contains(cv::Point(cvRound(start.x), cvRound(start.y)))) return std::nullopt;
  // A corner needs gradient in two directions: the smaller eigenvalue of the structure tensor
  // over the window must be a fair share of the larger (an edge alone has one large one).
  const cv::Rect patch(cvRound(start.x) - w, cvRound(start.y) - w, 2 * w + 1, 2 * w + 1);
  cv::Mat gx, gy;
  cv::Sobel(gray(patch), gx, CV_64F, 1, 0);
  cv::Sobel(gray(patch), gy, CV_64F, 0, 1);
  const double sxx = gx.dot(gx), syy = gy.dot(gy), sxy = gx.dot(gy);
  const double mean = 0.5 * (sxx + syy);
  const double spread = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  const double lmin = mean - spread, lmax = mean + spread;
  if (lmax <= 1e-9 || lmin < 0.05 * lmax) return std::nullopt;
  std::vector<cv::Point2f> corner{start};
  cv::cornerSubPix(gray, corner, cv::Size(w, w), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  const Eigen::Vector2d out(corner[0].x, corner[0].y);
  if (!out.allFinite() || (out - click_px).norm() > options.max_shift_px) return std::nullopt;
  return out;
}

}  // namespace lookout
