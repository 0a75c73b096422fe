#include "core/horizon/template_check.h"

#include "core/horizon/hull_point_match.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace lookout {

TemplateDistinctiveness CheckTemplateDistinctiveness(const cv::Mat& image, const cv::Rect& rect,
                                                     const TemplateCheckOptions& options) {
  TemplateDistinctiveness out;
  const cv::Rect inside = rect & cv::Rect(0, 0, image.cols, image.rows);
  if (rect.area() == 0 || inside != rect) {
    out.reason = "the template does not lie inside the image";
    return out;
  }
  const cv::Mat grey = GreyFloat(image);
  const cv::Mat templ = grey(rect);
  cv::Scalar mean, sd;
  cv::meanStdDev(templ, mean, sd);
  out.contrast = sd[0];
  if (out.contrast < options.min_contrast) {
    out.reason = "the patch is nearly flat: nothing to lock on to";
    return out;
  }
  // One pixel beyond the search reach, so that maxima on the map's border (slopes cut off by
  // it) can be left out.
  const int reach = static_cast<int>(std::ceil(options.search_radius_px)) + 1;
  const cv::Rect area =
      cv::Rect(rect.x - reach, rect.y - reach, rect.width + 2 * reach, rect.height + 2 * reach) &
      cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat score;
  cv::matchTemplate(grey(area), templ, score, cv::TM_CCOEFF_NORMED);
  const cv::Point own(rect.x - area.x, rect.y - area.y);
  cv::Mat dilated;
  cv::dilate(score, dilated, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  for (int y = 1; y + 1 < score.rows; ++y) {
    for (int x = 1; x + 1 < score.cols; ++x) {
      const float s = score.at<float>(y, x);
      if (s < dilated.at<float>(y, x)) continue;  // not a local maximum
      const double dx = x - own.x, dy = y - own.y;
      if (std::hypot(dx, dy) < options.min_peak_distance_px) continue;
      if (std::hypot(dx, dy) > options.search_radius_px + 0.5) continue;
      if (s > out.second_peak) {
        out.second_peak = s;
        out.second_offset_px = {dx, dy};
      }
    }
  }
  out.distinct = out.second_peak < options.max_second_peak;
  if (!out.distinct) {
    char text[160];
    std::snprintf(
        text, sizeof text,
        "a place %.0f, %.0f px away correlates %.2f with it: the tracker could jump there",
        out.second_offset_px.x(), out.second_offset_px.y(), out.second_peak);
    out.reason = text;
  }
  return out;
}

}  // namespace lookout
