#pragma once

#include <QString>

namespace lookout::gui {

class MainWindow;

// `--screenshot FILE --after-frames N`: once a recording opens, plays N frames as fast as they
// process, saves the whole window (plan view rendered) as PNG and quits with 0; quits with 1
// on an error or after a timeout. Message boxes are off.
void SetUpScreenshot(MainWindow* window, const QString& file, int after_frames);

}  // namespace lookout::gui
