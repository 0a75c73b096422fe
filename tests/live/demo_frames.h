#pragma once

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace lookout::testing {

// Four stereo pairs of the demo scenario at 640x360, `frame_step` frames apart, rendered once
// per process and step: a real scene with moving ships for the encoder.
const std::pair<std::vector<cv::Mat>, std::vector<cv::Mat>>& DemoFrames(int frame_step);

}  // namespace lookout::testing
