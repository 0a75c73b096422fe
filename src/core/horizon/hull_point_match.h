#pragma once

#include "core/horizon/hull_points.h"

#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// Template localisation for hull points (ch. 7.2.2): normalised correlation near the expected
// place, the parabola of Eq. (4-10) on its peak, then a 2-D Gauss-Newton (Lucas-Kanade)
// refinement of the shift with a gain and an offset, the image interpolated by windowed sinc.

// Grey (mean of the channels) as CV_32F on the 0..255 scale, from 8- or 16-bit images with
// 1, 3 or 4 channels.
cv::Mat GreyFloat(const cv::Mat& image);

struct TemplateLocation {
  bool found = false;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // image position of template pixel (0, 0)
  double score = 0.0;                                // normalised correlation at the final position
  std::string failure;                               // why not found
};

// Finds `grey_template` in `image` (BGR or grey, any depth GreyFloat takes) with its pixel
// (0, 0) within options.search_radius_px of `expected_origin`.
TemplateLocation LocateTemplate(const cv::Mat& image, const cv::Mat& grey_template,
                                const Eigen::Vector2d& expected_origin,
                                const HullPointOptions& options);

// Value and gradient of a CV_32F image at a sub-pixel position by windowed-sinc (Lanczos)
// interpolation with `a` lobes (1..4), weights normalised to sum 1; the position must lie at
// least a - 1 px inside the image and a px from its far edges.
double SampleLanczos(const cv::Mat& grey, double x, double y, int a, Eigen::Vector2d* gradient);

}  // namespace lookout
