#pragma once

#include "gui/alert_marks.h"
#include "gui/display_colors.h"
#include "gui/display_frame.h"

#include <optional>

#include <QPainter>
#include <QRectF>
#include <QTransform>

namespace lookout::gui {

// Which overlays the video view draws; each can be switched on and off.
struct OverlaySwitches {
  bool horizon = true;
  bool salient = false;  // many points: off unless looking into the detection
  bool matches = true;
  bool clusters = false;
  bool targets = true;
};

// What one pane of the video view shows: which image, where it lies on screen.
struct OverlayPane {
  bool left = true;            // the left image (targets and clusters live there)
  QTransform image_to_widget;  // original image pixels -> widget coordinates
  QRectF clip;                 // the pane, in widget coordinates
};

// Draws the switched-on overlays of `frame` over one pane, in widget coordinates so markers and
// labels keep their size at any zoom. A target with an alert (`marks`) has its box doubled
// and drawn in the alert's colour, dark in the off phase of its flash.
void PaintOverlays(QPainter& painter, const OverlayPane& pane, const DisplayFrame& frame,
                   const OverlaySwitches& switches, int selected_id, const DisplayColors& colors,
                   const TargetAlertMarks& marks = {});

// The label of a target box: number, range, bearing, speed and course (in parentheses until the
// vector is valid), and the AIS name of a fused target.
// `heading_deg`: own true heading, to show bearing and course true ("T"; FormatDirection).
QString TargetLabel(const Target& target, const QString& ais_name = {},
                    const std::optional<double>& heading_deg = std::nullopt);

}  // namespace lookout::gui
