#pragma once

#include "core/horizon/sea_sky_line.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

// Refinement of a sea-sky line at full resolution (beyond ch. 7.3): the sub-pixel row of the
// edge in each column near a given line, then a robust straight-line fit to those rows.

// v = v_at_u0 + slope (u - u0), image v downwards (Eq. 7-3 with the dissertation's θH:
// slope = tan θH).
struct ImageLine {
  double v_at_u0 = 0.0;
  double slope = 0.0;
  double RowAt(double u, double u0) const { return v_at_u0 + slope * (u - u0); }
};

// The edge found in one column.
struct ColumnEdge {
  double u = 0.0;
  double v = 0.0;         // sub-pixel row of the strongest gradient of the wanted sign
  double strength = 0.0;  // its gradient, grey levels per pixel
};

struct ColumnScan {
  std::vector<ColumnEdge> edges;
  int columns_measured = 0;  // columns looked at, across the whole width
  int columns_in_view = 0;   // of those, where the line lies inside the image
};

// For every column_step-th column where `line` is in the image: the grey profile of Eq. (8-1)
// averaged over the strip of columns around it, its central difference, and the row of the
// topmost strong difference of sign `polarity` (0: either sign) within `half_height_px` of the
// line (see first_edge_ratio), to sub-pixel by a
// parabola through the peak and its neighbours (as Eq. 4-10 does for SSD minima).
ColumnScan MeasureColumnEdges(const cv::Mat& image, double u0, const ImageLine& line,
                              double half_height_px, int polarity,
                              const SeaSkyLineOptions& options);

// Beyond ch. 7.3: how much more texture lies below `line` than above it, as
// (T_below + 1) / (T_above + 1), T the mean absolute row-to-row difference of the Eq. (8-1)
// grey at full resolution in `band_px` rows beyond `gap_px` on each side, over ~96 columns.
// The sky above the sea-sky line is smooth and the sea below it is not; a swell band or the
// edge of far, fine waves has sea on both sides.
double TextureRatioBelowAbove(const cv::Mat& image, double u0, const ImageLine& line, double gap_px,
                              int band_px);

struct RobustLineFit {
  bool ok = false;
  ImageLine line;
  int inliers = 0;      // edges within inlier_threshold_px of the line
  double rms_px = 0.0;  // their residual rms
};

// RANSAC (MSAC score) over pairs of edges, `initial` as the first hypothesis; then IRLS.
RobustLineFit FitLineRansac(const std::vector<ColumnEdge>& edges, double u0,
                            const ImageLine& initial, const SeaSkyLineOptions& options);
// Iteratively reweighted least squares from `initial` with the Tukey biweight or Huber loss,
// scale from the MAD of the edges near the line (floored at min_scale_px).
RobustLineFit FitLineIrls(const std::vector<ColumnEdge>& edges, double u0, const ImageLine& initial,
                          const SeaSkyLineOptions& options);

}  // namespace lookout
