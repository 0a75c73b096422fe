#pragma once

#include "core/horizon/horizon_edges.h"
#include "core/horizon/sea_sky_line.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

// The strongest straight line of the edge pixels, in the coarse image, as Eq. (7-11):
// r = -(u - u0) sin θH + (v - v0) cos θH about the image centre (u0, v0), with the
// dissertation's θH (dv/du = tan θH) in [-max_theta_deg, max_theta_deg].
struct HoughPeak {
  bool found = false;
  double theta_rad = 0.0;
  double r = 0.0;         // coarse pixels
  int votes = 0;          // in the peak's cell and its two neighbours in r
  double coverage = 0.0;  // votes / coarse columns the line crosses inside the image
  int polarity = 0;       // of the edge pixels that voted (one accumulator per polarity)
  // The line in coarse pixels: y = y_at_x0 + tan θH (x - x0), x0 the coarse centre column.
  double SlopeDvDu() const;
};

// The `max_peaks` strongest lines, strongest first, each the best of its neighbourhood (within
// 3 degrees and 4 coarse pixels of r no stronger line). Lines crossing fewer than a quarter of
// the columns (corners) are left out.
std::vector<HoughPeak> HoughSeaSkyLines(const HorizonEdges& edges, const cv::Size& coarse_size,
                                        const SeaSkyLineOptions& options, int max_peaks);

}  // namespace lookout
