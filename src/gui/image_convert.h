#pragma once

#include <QImage>
#include <opencv2/core.hpp>

namespace lookout::gui {

// Deep copy of an 8-bit OpenCV image (BGR, BGRA or grey) as a QImage in Format_RGB32, the
// format QPainter draws fastest. Returns a null QImage for an empty or unsupported matrix.
// Call it on a worker thread: the GUI thread only paints.
QImage MatToQImage(const cv::Mat& image);

}  // namespace lookout::gui
