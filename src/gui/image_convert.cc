#include "gui/image_convert.h"

namespace lookout::gui {

QImage MatToQImage(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) return {};
  QImage::Format format;
  switch (image.channels()) {
    case 1:
      format = QImage::Format_Grayscale8;
      break;
    case 3:
      format = QImage::Format_BGR888;
      break;
    case 4:
      // OpenCV's BGRA byte order is Qt's ARGB32 on little-endian machines only; go through
      // RGBA8888 (byte order on every machine) after swapping the channels.
      format = QImage::Format_RGBA8888;
      break;
    default:
      return {};
  }
  cv::Mat source = image;
  if (image.channels() == 4) {
    cv::Mat rgba(image.size(), image.type());
    const int from_to[] = {0, 2, 1, 1, 2, 0, 3, 3};
    cv::mixChannels(&image, 1, &rgba, 1, from_to, 4);
    source = rgba;
  }
  // The wrapping QImage borrows the matrix's memory; convertToFormat() makes the copy.
  const QImage wrapped(source.data, source.cols, source.rows, static_cast<int>(source.step),
                       format);
  return wrapped.convertToFormat(QImage::Format_RGB32);
}

}  // namespace lookout::gui
