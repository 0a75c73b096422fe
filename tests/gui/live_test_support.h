#pragma once

// Shared by the live GUI tests: a simulator recording played as two live cameras.

#include "gui/live_session.h"

#include "gui_test_support.h"

namespace lookout::gui::testing {

// The demo's first `frames` frames (DemoRecording) as cameras: its left.mkv and right.mkv as
// `file:` specs (each read at its frame rate, as a camera delivers), its calibration.yaml as
// their rig. The files start over when they end, after the core's reconnection back-off.
inline LiveConnection DemoCameras(int frames) {
  const QDir demo(DemoRecording(frames));
  LiveConnection cameras;
  cameras.left = QStringLiteral("file:") + demo.filePath(QStringLiteral("left.mkv"));
  cameras.right = QStringLiteral("file:") + demo.filePath(QStringLiteral("right.mkv"));
  cameras.rig_path = demo.filePath(QStringLiteral("calibration.yaml"));
  return cameras;
}

}  // namespace lookout::gui::testing
