#pragma once

#include "core/image/rectification.h"
#include "core/pipeline/frame_result.h"
#include "core/sim/scene.h"

#include <optional>
#include <vector>

namespace lookout {

// What a measured point really was, from the simulator's scene.
struct PointTruth {
  bool on_target = false;      // a vessel lies within the SSD window around it
  int vessel = -1;             // which one
  double disparity_px = 0.0;   // of the true surface point, in the rectified images
  double range_m = 0.0;        // its horizontal range
  double depth_span_px = 0.0;  // disparities seen in the window span this: > 1 on a depth edge
};

// Traces each point's left pixel back into the scene of frame `frame` (the left camera at its
// capture time): the vessel seen within `window_radius_px`, and that surface point's true
// disparity and range. For scoring measurements against ground truth. Where the window holds
// several depths (a depth edge: a nearer vessel, or container, hiding part of a farther one)
// the edge matched may be either's: the point is scored against the surface point of the
// window whose true disparity is nearest the measured one.
std::vector<PointTruth> ScorePoints(const SceneModel& scene, const StereoRectification& rect,
                                    const FrameResult& result, int frame, double window_radius_px);

}  // namespace lookout
