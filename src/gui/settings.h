#pragma once

// Every QSettings key of the GUI with its default, in one place (GUIDE §4). Values are stored
// under the organization and application names that main() sets ("Lookout", "lookout-gui").
namespace lookout::gui::settings {

// Folder the "Open recording" dialog starts in; default: the user's home folder.
inline constexpr const char* kLastRecordingParent = "player/last_recording_parent";
// Colour palette: "day", "dusk" or "night" (gui/palette.h).
inline constexpr const char* kPalette = "view/palette";
inline constexpr const char* kPaletteDefault = "day";
// Main window geometry (QWidget::saveGeometry); restored except in screenshot mode.
inline constexpr const char* kWindowGeometry = "window/geometry";

}  // namespace lookout::gui::settings
