#pragma once

#include <optional>

#include <QString>
#include <QStringList>

namespace lookout::gui {

// Display palettes for the bridge: a bright one for daylight, a dimmed one for dusk, and a dark
// one with red text for night watches (it keeps the officer's eyes dark-adapted).
enum class Palette { kDay, kDusk, kNight };

// "day", "dusk", "night" (case-insensitive); nullopt for anything else.
std::optional<Palette> ParsePalette(const QString& name);
QString PaletteName(Palette palette);
QStringList PaletteNames();

// Switches the whole application (Fusion style with this palette). Call on the GUI thread.
void ApplyPalette(Palette palette);
// The palette last applied (kDay before any call).
Palette CurrentPalette();

}  // namespace lookout::gui
