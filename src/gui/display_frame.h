#pragma once

#include "core/pipeline/frame_result.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QLineF>
#include <QMetaType>
#include <QPointF>

namespace lookout::gui {

// Overlay positions in the original (unrectified) images, mapped on the worker thread so the
// GUI thread only draws.
struct OverlayGeometry {
  std::vector<QPointF> salient_rising;   // left image, polarity +1 (dark to bright)
  std::vector<QPointF> salient_falling;  // left image, polarity -1
  std::vector<QPointF> match_left;       // verified points in the left image
  std::vector<QPointF> match_right;      // the same points in the right image
  std::optional<QLineF> horizon[2];      // each image's sea-sky line (by Side), when found
  std::vector<QPointF> hull_marks[2];    // hull reference points found (by Side)
};

// One processed frame as the display shows it: both images (converted off the GUI thread),
// the pipeline's result and what the status bar reports.
struct DisplayFrame {
  qint64 index = -1;
  double time_s = 0.0;
  QImage left;  // Format_RGB32
  QImage right;
  std::shared_ptr<const FrameResult> result;
  OverlayGeometry overlay;
  std::chrono::steady_clock::time_point read_at;  // left the playback thread
  int64_t dropped_frames = 0;                     // by the processing slot, so far
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(std::shared_ptr<const lookout::gui::DisplayFrame>)
