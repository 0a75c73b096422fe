#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace lookout {

// One left/right pair as it leaves a source: BGR 8-bit images and their capture times.
struct StereoFrame {
  int64_t index = -1;         // 0-based frame number within the source
  double left_time_s = 0.0;   // capture time of the left image, seconds from the start
  double right_time_s = 0.0;  // capture time of the right image
  cv::Mat left;               // CV_8UC3, BGR
  cv::Mat right;              // CV_8UC3, BGR
};

}  // namespace lookout
