#pragma once

#include "gui/palette.h"

#include <QColor>

namespace lookout::gui {

// Colours of what the views draw themselves (plan view, video overlays), per palette. The
// night set keeps to dim reds and ambers on black and carries no information in a red/green
// difference: bright or blue-green light would spoil a dark-adapted eye (IEC 62288's night
// colours), so states differ by shape and brightness as well as by hue.
struct DisplayColors {
  // Plan view.
  QColor plan_background;
  QColor range_ring;
  QColor bearing_ring;
  QColor plan_text;
  QColor own_ship;
  QColor target;  // tracking
  QColor target_acquiring;
  QColor target_lost;
  QColor ais;       // AIS stations the cameras do not see (IEC 62288 triangles)
  QColor selected;  // highlight of the selected target, in every view
  QColor trail;
  QColor cpa;
  // Video overlays.
  QColor salient_rising;   // polarity +1
  QColor salient_falling;  // polarity -1
  QColor match;
  QColor cluster;
  QColor target_box;
  QColor horizon;
  QColor label_text;
  QColor label_background;  // with alpha
  QColor video_surround;
  // Alerts (IEC 62923-1): the priority symbols in the alert list, and the alerted target in
  // every view. Three hues far apart in every palette (red, orange, yellow), and shapes that
  // differ too: a triangle for an alarm, a circle for a warning, a square for a caution.
  QColor alert_alarm;
  QColor alert_warning;
  QColor alert_caution;
  QColor alert_mark;      // the "!" and state marks drawn on a symbol
  QColor alert_row_text;  // text on a table row lit in an alert colour (the flashing phase)
  double alert_row_brightness = 1.0;  // of that row's alert colour: a lit row is a large area
  QColor guard_zone;                  // the guard zone on the plan
  // How bright the camera images are drawn, 0..1: full-brightness video would blind an
  // officer whose eyes have adapted to the dark bridge.
  double video_brightness = 1.0;
};

const DisplayColors& ColorsFor(Palette palette);

}  // namespace lookout::gui
