#pragma once

// Where the wizards get their images and survey tables: plain C++ (no Qt), so the loading can
// run on a worker thread. The mathematics is in core/calib; this only reads files.

#include "core/calib/surveyed_points.h"
#include "core/geometry/rig.h"

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace lookout::gui {

// Images of one camera with a label each (file name or "frame 12").
struct LabelledImages {
  std::vector<std::string> labels;
  std::vector<cv::Mat> images;  // BGR 8-bit
};

// A camera's board images in `folder`, in name order: the files whose names start with the
// camera's side ("left_03.png") when there are any, else every image there (a folder per
// camera). Throws lookout::Error naming the folder when it does not exist.
std::vector<std::string> ListCameraImages(const std::string& folder, Side side);
// Reads image files; throws lookout::Error naming the file that does not load.
LabelledImages ReadImages(const std::vector<std::string>& paths);
// Every `step`-th frame of a recording from `first`, at most `max_views`, both cameras.
std::array<LabelledImages, 2> ReadRecordingViews(const std::string& dir, int first, int step,
                                                 int max_views);
// One frame of a recording, both cameras.
std::array<cv::Mat, 2> ReadRecordingFrame(const std::string& dir, int index);

}  // namespace lookout::gui
