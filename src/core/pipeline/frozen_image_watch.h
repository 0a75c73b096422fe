#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace lookout {

// Tells a frozen camera from a live one (issue 19's sensor alerts, issue 25's fault): a live
// sensor's noise changes every image, while a camera whose encoder or driver hangs repeats its
// last image bit for bit as the frames' clock goes on. Compares a signature of every fourth
// row, a quarter of the bytes.
class FrozenImageWatch {
 public:
  // True when `image` is the same as the one at the previous, earlier, time. An empty image
  // (a camera lost) or the same time again (a frame analysed twice) is not a repeat.
  bool Repeated(const cv::Mat& image, double time_s);
  void Reset() { have_ = false; }

 private:
  uint64_t signature_ = 0;
  double time_s_ = 0.0;
  bool have_ = false;
};

}  // namespace lookout
