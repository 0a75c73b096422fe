#pragma once

#include "core/stereo/measured_point.h"
#include "core/track/target.h"

#include <vector>

namespace lookout {

struct ClusterOptions;

// A measured point in the "levelled image" the clustering works in: azimuth and elevation in
// the world frame times the focal length. On a level ship these are the image's column and
// row (up to a shift); while the ship rolls they do not move with the picture.
struct LevelledPoint {
  double u = 0.0, v = 0.0;  // levelled pixels, u to starboard, v down
  double disparity_px = 0.0;
};
LevelledPoint Level(const MeasuredPoint& point, double focal_px);

// A frame's cluster with its levelled position, as the tracker needs it.
struct FrameCluster {
  Cluster cluster;                  // image-space summary for overlays
  LevelledPoint levelled;           // running mean (Fig. 6-2)
  double u_min = 0.0, u_max = 0.0;  // levelled extent
};

// Disparity tolerance of a cluster or gate at disparity d: the absolute one or a share of d.
double DisparityTolerance(double disparity_px, double absolute_px, double share);

// Fig. 6-2: points join the nearest cluster whose running mean is within the thresholds (same
// polarity when asked), and the mean is updated; others start a cluster. Clusters of fewer
// than min_points are dropped. Order of the result: by first point.
std::vector<FrameCluster> ClusterPoints(const std::vector<MeasuredPoint>& points, double focal_px,
                                        const ClusterOptions& options);

}  // namespace lookout
