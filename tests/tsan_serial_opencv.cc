// Linked into every program of a LOOKOUT_TSAN build (cmake/Helpers.cmake): OpenCV's
// parallel_for_ runs on the calling thread. Its TBB workers are not instrumented, so TSan saw
// them read the caller's stack and the caller reuse it afterwards, but not TBB's join in
// between (scripts/sanitizers/tsan.supp). Our own threads are what the TSan run is for.
#include <opencv2/core/utility.hpp>

namespace {
const bool kOpenCvSerial = [] {
  cv::setNumThreads(0);
  return true;
}();
}  // namespace
