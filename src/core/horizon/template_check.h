#pragma once

#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// Whether a hull-point template can be told apart from its surroundings (ch. 7.2.2): the
// tracker searches search_radius_px around the last place by normalised correlation, so no
// other place within that reach may look like the template.
struct TemplateDistinctiveness {
  bool distinct = false;
  // Best correlation of the template at a local maximum other than its own place (-1: none).
  double second_peak = -1.0;
  Eigen::Vector2d second_offset_px = Eigen::Vector2d::Zero();  // where, from its own place
  double contrast = 0.0;  // standard deviation of the template's grey values
  std::string reason;     // why not distinct; empty otherwise
};

struct TemplateCheckOptions {
  double search_radius_px = 10.0;  // the tracker's HullPointOptions::search_radius_px
  double max_second_peak = 0.7;    // a second peak this similar would be confused with it
  double min_contrast = 8.0;       // grey levels (0..255): flatter patches have no corner
  int min_peak_distance_px = 2;    // local maxima nearer the own place are its own peak
};

// Correlates the patch `rect` of `image` (BGR or grey, 8 or 16 bit) with its neighbourhood.
TemplateDistinctiveness CheckTemplateDistinctiveness(const cv::Mat& image, const cv::Rect& rect,
                                                     const TemplateCheckOptions& options = {});

}  // namespace lookout
