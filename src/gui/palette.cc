#include "gui/palette.h"

#include <QApplication>
#include <QColor>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>

namespace lookout::gui {
namespace {

Palette current_palette = Palette::kDay;  // GUI thread only

// A palette from a few base colours, with dimmer disabled text.
QPalette MakePalette(const QColor& window, const QColor& base, const QColor& text,
                     const QColor& button, const QColor& highlight,
                     const QColor& highlighted_text) {
  QPalette p;
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::ToolTipBase, base);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, text.darker(150));
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, button);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, highlight.lighter(150));
  p.setColor(QPalette::Highlight, highlight);
  p.setColor(QPalette::HighlightedText, highlighted_text);
  p.setColor(QPalette::Link, highlight);
  p.setColor(QPalette::Light, button.lighter(130));
  p.setColor(QPalette::Midlight, button.lighter(115));
  p.setColor(QPalette::Mid, button.darker(130));
  p.setColor(QPalette::Dark, button.darker(160));
  p.setColor(QPalette::Shadow, button.darker(250));
  for (const auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
    p.setColor(QPalette::Disabled, role, text.darker(200));
  }
  return p;
}

}  // namespace

std::optional<Palette> ParsePalette(const QString& name) {
  const QString lower = name.trimmed().toLower();
  if (lower == QLatin1String("day")) return Palette::kDay;
  if (lower == QLatin1String("dusk")) return Palette::kDusk;
  if (lower == QLatin1String("night")) return Palette::kNight;
  return std::nullopt;
}

QString PaletteName(Palette palette) {
  switch (palette) {
    case Palette::kDay:
      return QStringLiteral("day");
    case Palette::kDusk:
      return QStringLiteral("dusk");
    case Palette::kNight:
      return QStringLiteral("night");
  }
  return QStringLiteral("day");
}

QStringList PaletteNames() {
  return {QStringLiteral("day"), QStringLiteral("dusk"), QStringLiteral("night")};
}

void ApplyPalette(Palette palette) {
  // Fusion draws every widget from the palette, so all three look alike on every desktop.
  if (QApplication::style()->objectName().compare(QLatin1String("fusion"), Qt::CaseInsensitive)) {
    if (QStyle* fusion = QStyleFactory::create(QStringLiteral("Fusion"))) {
      QApplication::setStyle(fusion);  // the application takes ownership
    }
  }
  // Before setPalette(): widgets read CurrentPalette() in the PaletteChange it sends.
  current_palette = palette;
  switch (palette) {
    case Palette::kDay:
      QApplication::setPalette(QApplication::style()->standardPalette());
      break;
    case Palette::kDusk:
      QApplication::setPalette(MakePalette(QColor(0x2b, 0x33, 0x40), QColor(0x1e, 0x24, 0x2e),
                                           QColor(0xc8, 0xd0, 0xdc), QColor(0x35, 0x3e, 0x4d),
                                           QColor(0x2f, 0x8f, 0x9d), QColor(0xf0, 0xf4, 0xf8)));
      break;
    case Palette::kNight:
      QApplication::setPalette(MakePalette(QColor(0x0c, 0x0c, 0x0c), QColor(0x05, 0x05, 0x05),
                                           QColor(0xb0, 0x30, 0x30), QColor(0x16, 0x10, 0x10),
                                           QColor(0x60, 0x18, 0x18), QColor(0xe0, 0x60, 0x60)));
      break;
  }
}

Palette CurrentPalette() { return current_palette; }

}  // namespace lookout::gui
