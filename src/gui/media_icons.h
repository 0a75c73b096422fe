#pragma once

#include <QColor>
#include <QIcon>

namespace lookout::gui {

enum class MediaGlyph { kPlay, kPause, kStepForward, kStepBackward, kLoop, kRecord, kStop };

// Media-control icons drawn in `color` (the palette's button text), so they stay visible in
// the dusk and night palettes (the style's stock icons are dark pixmaps); faded when disabled.
QIcon MediaIcon(MediaGlyph glyph, const QColor& color);

}  // namespace lookout::gui
