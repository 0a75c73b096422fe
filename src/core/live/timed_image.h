#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace lookout {

// One camera image as it arrived: seconds on the live clock (steady, shared by both cameras
// of a rig) and its number within the stream.
struct TimedImage {
  cv::Mat image;  // CV_8UC3, BGR
  double time_s = 0.0;
  int64_t sequence = 0;
};

}  // namespace lookout
