#pragma once

#include "core/horizon/sea_sky_line.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

// The coarse stage of sea-sky line detection (ch. 7.3.3 - 7.3.5): a shrunk, smoothed grey copy
// and its near-horizontal Sobel edges.

// The image shrunk by an integer factor (area average), as Eq. (8-1) grey, smoothed (ch. 7.3.4).
struct CoarseImage {
  cv::Mat gray;   // CV_8UC1
  int scale = 1;  // full-resolution pixels per coarse pixel, each axis
};
CoarseImage MakeCoarseImage(const cv::Mat& image, const SeaSkyLineOptions& options);

// ch. 7.3.5: the difference between the brightest and darkest grey levels, each taken at
// `percentile` % from its end of the histogram (0: the extremes themselves).
double ImageContrast(const cv::Mat& gray, double percentile);
// ch. 7.3.5: Sobel threshold for a contrast: 25 / 50 / 75, or the continuous version.
double SobelThreshold(double contrast, const SeaSkyLineOptions& options);

// One edge pixel of the coarse image that may lie on the sea-sky line.
struct HorizonEdgePixel {
  float x = 0.0f, y = 0.0f;  // coarse pixel
  float theta_rad = 0.0f;    // its own direction, the dissertation's θ (dv/du = tan θ)
  int polarity = 0;          // sign of the vertical gradient: +1 brighter below, -1 darker below
};

struct HorizonEdges {
  std::vector<HorizonEdgePixel> pixels;
  double contrast = 0.0;
  double threshold = 0.0;
};

// Fig. 7-5: the four Sobel masks; a pixel is an edge where the largest response exceeds the
// threshold. Kept only when its direction lies within θH's range (plus the orientation
// tolerance), and, with thin_edges, when it is the vertical maximum of its edge.
HorizonEdges DetectHorizonEdges(const cv::Mat& gray, const SeaSkyLineOptions& options);

}  // namespace lookout
