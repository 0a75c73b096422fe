#include "gui/application.h"

#include "gui/demo_recording.h"
#include "gui/main_window.h"
#include "gui/palette.h"
#include "gui/screenshot_mode.h"
#include "gui/settings.h"

#include <cstdio>
#include <optional>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

namespace lookout::gui {
namespace {

void PrintError(const QString& message) {
  std::fprintf(stderr, "lookout-gui: %s\n", qPrintable(message));
}

struct CommandLine {
  QString recording;   // empty: the demo
  QString screenshot;  // empty: interactive
  int after_frames = 1;
  std::optional<Palette> palette;
  bool levelled = false;
  bool options_panel = false;
};

// Parses the arguments of `app`; on a bad command line prints why and returns nullopt.
std::optional<CommandLine> ParseCommandLine(const QApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QCoreApplication::translate("main",
                                  "Lookout: stereo-vision lookout assistant. Plays a "
                                  "stereo recording; without one, the bundled demo."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      QStringLiteral("recording"),
      QCoreApplication::translate("main", "Recording folder (holding recording.yaml)."),
      QStringLiteral("[RECORDING]"));
  const QCommandLineOption screenshot_option(
      QStringLiteral("screenshot"),
      QCoreApplication::translate("main",
                                  "Play as fast as possible, save the main window to <file> "
                                  "(PNG) and exit."),
      QStringLiteral("file"));
  const QCommandLineOption after_frames_option(
      QStringLiteral("after-frames"),
      QCoreApplication::translate("main", "With --screenshot: grab after <n> frames (default 1)."),
      QStringLiteral("n"), QStringLiteral("1"));
  const QCommandLineOption palette_option(
      QStringLiteral("palette"),
      QCoreApplication::translate("main", "Colour palette: day, dusk or night."),
      QStringLiteral("name"));
  const QCommandLineOption levelled_option(
      QStringLiteral("levelled"),
      QCoreApplication::translate("main", "Show the video levelled: each sea-sky line level "
                                          "at a fixed row (Fig. 7-1b)."));
  const QCommandLineOption options_panel_option(
      QStringLiteral("options-panel"),
      QCoreApplication::translate("main", "Show the Options panel (View ▸ Options)."));
  parser.addOption(options_panel_option);
  parser.addOption(levelled_option);
  parser.addOption(screenshot_option);
  parser.addOption(after_frames_option);
  parser.addOption(palette_option);
  parser.process(app);  // --help, --version and unknown options exit here

  CommandLine line;
  line.levelled = parser.isSet(levelled_option);
  line.options_panel = parser.isSet(options_panel_option);
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    PrintError(QStringLiteral("expected at most one recording, got %1").arg(positional.size()));
    return std::nullopt;
  }
  if (!positional.isEmpty()) line.recording = QDir(positional.front()).absolutePath();
  line.screenshot = parser.value(screenshot_option);
  bool ok = false;
  line.after_frames = parser.value(after_frames_option).toInt(&ok);
  if (!ok || line.after_frames < 1) {
    PrintError(QStringLiteral("--after-frames wants a whole number >= 1, got '%1'")
                   .arg(parser.value(after_frames_option)));
    return std::nullopt;
  }
  if (parser.isSet(after_frames_option) && line.screenshot.isEmpty()) {
    PrintError(QStringLiteral("--after-frames only makes sense with --screenshot"));
    return std::nullopt;
  }
  if (parser.isSet(palette_option)) {
    line.palette = ParsePalette(parser.value(palette_option));
    if (!line.palette) {
      PrintError(QStringLiteral("--palette wants one of %1, got '%2'")
                     .arg(PaletteNames().join(QStringLiteral(", ")), parser.value(palette_option)));
      return std::nullopt;
    }
  }
  return line;
}

}  // namespace

int RunApplication(int argc, char** argv) {
  // Before the QApplication exists, or the VTK view gets a context it cannot use (GUIDE §4).
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("Lookout"));
  QCoreApplication::setOrganizationDomain(QStringLiteral("lookout.github.io"));
  QCoreApplication::setApplicationName(QStringLiteral("lookout-gui"));
  QCoreApplication::setApplicationVersion(QStringLiteral(LOOKOUT_VERSION));
  QGuiApplication::setApplicationDisplayName(QStringLiteral("Lookout"));
  QGuiApplication::setDesktopFileName(QStringLiteral("io.github.lookout.Lookout"));

  const std::optional<CommandLine> line = ParseCommandLine(app);
  if (!line) return 2;
  const bool screenshot_mode = !line->screenshot.isEmpty();

  Palette palette = Palette::kDay;
  if (line->palette) {
    palette = *line->palette;
  } else if (!screenshot_mode) {
    palette =
        ParsePalette(QSettings().value(settings::kPalette, settings::kPaletteDefault).toString())
            .value_or(Palette::kDay);
  }
  ApplyPalette(palette);

  MainWindow window;
  if (screenshot_mode) {
    SetUpScreenshot(&window, line->screenshot, line->after_frames);
  } else {
    window.RestoreLayout();
    QObject::connect(&app, &QCoreApplication::aboutToQuit, &window,
                     [&window] { window.SaveLayout(); });
  }
  if (line->levelled) window.SetLevelledVideo(true);
  if (line->options_panel) window.ShowOptionsPanel(true);
  window.show();

  QString recording = line->recording;
  if (recording.isEmpty()) {
    const DemoResult demo = EnsureDemoRecording(&window);
    if (demo.ok) {
      recording = demo.dir;
    } else if (screenshot_mode) {
      PrintError(demo.cancelled ? QStringLiteral("demo generation cancelled") : demo.error);
      return 1;
    } else if (demo.cancelled) {
      window.statusBar()->showMessage(QCoreApplication::translate(
          "main", "Demo generation cancelled. Open a recording with File ▸ Open recording…"));
    } else {
      window.ReportError(demo.error);
    }
  }
  if (!recording.isEmpty()) window.OpenRecording(recording);
  return QApplication::exec();
}

}  // namespace lookout::gui
