#include "core/pipeline/frozen_image_watch.h"

namespace lookout {
namespace {

// FNV-1a over every fourth row and the image's size.
uint64_t Signature(const cv::Mat& image) {
  uint64_t hash = 1469598103934665603ull;
  const auto mix = [&hash](uint64_t value) { hash = (hash ^ value) * 1099511628211ull; };
  mix(static_cast<uint64_t>(image.cols) << 32 | static_cast<uint64_t>(image.rows));
  const size_t row_bytes = image.cols * image.elemSize();
  for (int y = 0; y < image.rows; y += 4) {
    const uchar* row = image.ptr(y);
    for (size_t i = 0; i < row_bytes; ++i) mix(row[i]);
  }
  return hash;
}

}  // namespace

bool FrozenImageWatch::Repeated(const cv::Mat& image, double time_s) {
  if (image.empty()) {
    have_ = false;
    return false;
  }
  if (have_ && time_s == time_s_) return false;
  const uint64_t signature = Signature(image);
  const bool repeated = have_ && time_s > time_s_ && signature == signature_;
  signature_ = signature;
  time_s_ = time_s;
  have_ = true;
  return repeated;
}

}  // namespace lookout
