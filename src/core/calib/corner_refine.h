#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

struct CornerRefineOptions {
  int half_window_px = 5;     // cornerSubPix window half size
  double max_shift_px = 4.0;  // a refinement that moves further than this is refused
};

// Sub-pixel position of the checker corner (or X-junction) nearest a click, for the wizards'
// surveyed-point and hull-point pages. nullopt when there is no corner there (flat patch, edge
// only, or the refinement ran away).
std::optional<Eigen::Vector2d> RefineCorner(const cv::Mat& image, const Eigen::Vector2d& click_px,
                                            const CornerRefineOptions& options = {});

}  // namespace lookout
