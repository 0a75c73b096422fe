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
  // How bright the camera images are drawn, 0..1: full-brightness video would blind an
  // officer whose eyes have adapted to the dark bridge.
  double video_brightness = 1.0;
};

const DisplayColors& ColorsFor(Palette palette);

}  // namespace lookout::gui
