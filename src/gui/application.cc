#include "gui/application.h"

#include "gui/demo_recording.h"
#include "gui/live_session.h"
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

namespace lookout::gui {
namespace {

void PrintError(const QString& message) {
  std::fprintf(stderr, "lookout-gui: %s\n", qPrintable(message));
}

struct CommandLine {
  QString recording;  // empty: the demo (unless live)
  bool live = false;  // --live LEFT_SPEC RIGHT_SPEC
  QString left_spec, right_spec;
  QString rig;         // --rig; empty: the rig used last
  QString screenshot;  // empty: interactive
  int after_frames = 1;
  std::optional<Palette> palette;
  bool levelled = false;
  QString plan_orientation;  // --plan: head, north or course; empty: as last used
  bool options_panel = false;
};

// Parses the arguments of `app`; on a bad command line prints why and returns nullopt.
std::optional<CommandLine> ParseCommandLine(const QApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QCoreApplication::translate("main",
                                  "Lookout: stereo-vision lookout assistant. Plays a "
                                  "stereo recording; without one, the bundled demo. With "
                                  "--live, shows two live cameras instead."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      QStringLiteral("recording"),
      QCoreApplication::translate("main",
                                  "Recording folder (holding recording.yaml); with --live the "
                                  "two cameras' source specs, left then right."),
      QStringLiteral("[RECORDING | LEFT_SPEC RIGHT_SPEC]"));
  const QCommandLineOption live_option(
      QStringLiteral("live"),
      QCoreApplication::translate(
          "main",
          "Connect live cameras LEFT_SPEC RIGHT_SPEC: v4l2:///dev/video0, "
          "rtsp://host/stream, gst:PIPELINE, file:VIDEO (see File ▸ Connect cameras…)."));
  const QCommandLineOption rig_option(
      QStringLiteral("rig"),
      QCoreApplication::translate("main",
                                  "With --live: the cameras' rig calibration <file> "
                                  "(default: the one used last)."),
      QStringLiteral("file"));
  parser.addOption(live_option);
  parser.addOption(rig_option);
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
      QCoreApplication::translate("main",
                                  "Show the video levelled: each sea-sky line level "
                                  "at a fixed row (Fig. 7-1b)."));
  const QCommandLineOption options_panel_option(
      QStringLiteral("options-panel"),
      QCoreApplication::translate("main", "Show the Options panel (View ▸ Options)."));
  parser.addOption(options_panel_option);
  parser.addOption(levelled_option);
  parser.addOption(screenshot_option);
  parser.addOption(after_frames_option);
  parser.addOption(palette_option);
  const QCommandLineOption plan_option(
      QStringLiteral("plan"),
      QCoreApplication::translate("main",
                                  "Plan view orientation: head (head-up), north (north-up) or "
                                  "course (course-up); north and course need own heading."),
      QStringLiteral("orientation"));
  parser.addOption(plan_option);
  parser.process(app);  // --help, --version and unknown options exit here

  CommandLine line;
  line.levelled = parser.isSet(levelled_option);
  line.options_panel = parser.isSet(options_panel_option);
  const QStringList positional = parser.positionalArguments();
  line.live = parser.isSet(live_option);
  if (line.live) {
    if (positional.size() != 2) {
      PrintError(QStringLiteral("--live wants two camera specs, LEFT_SPEC RIGHT_SPEC, got %1")
                     .arg(positional.size()));
      return std::nullopt;
    }
    line.left_spec = positional[0];
    line.right_spec = positional[1];
    line.rig = parser.value(rig_option);
    if (line.rig.isEmpty()) line.rig = QSettings().value(settings::kLiveRig).toString();
    if (line.rig.isEmpty()) {
      PrintError(
          QStringLiteral("--live needs the cameras' rig calibration: add --rig RIG.yaml "
                         "(none was used before to fall back on)"));
      return std::nullopt;
    }
    if (!QFileInfo(line.rig).isFile()) {
      PrintError(QStringLiteral("the rig file %1 does not exist").arg(line.rig));
      return std::nullopt;
    }
    line.rig = QFileInfo(line.rig).absoluteFilePath();
  } else if (parser.isSet(rig_option)) {
    PrintError(QStringLiteral("--rig only makes sense with --live"));
    return std::nullopt;
  }
  if (!line.live && positional.size() > 1) {
    PrintError(QStringLiteral("expected at most one recording, got %1").arg(positional.size()));
    return std::nullopt;
  }
  if (!line.live && !positional.isEmpty()) line.recording = QDir(positional.front()).absolutePath();
  line.screenshot = parser.value(screenshot_option);
  if (line.live && !line.screenshot.isEmpty()) {
    PrintError(QStringLiteral("--screenshot plays a recording; it does not combine with --live"));
    return std::nullopt;
  }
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
  if (parser.isSet(plan_option)) {
    line.plan_orientation = parser.value(plan_option);
    if (!QStringList{QStringLiteral("head"), QStringLiteral("north"), QStringLiteral("course")}
             .contains(line.plan_orientation)) {
      PrintError(QStringLiteral("--plan wants head, north or course, got '%1'")
                     .arg(line.plan_orientation));
      return std::nullopt;
    }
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
  if (!line->plan_orientation.isEmpty()) window.SetPlanOrientation(line->plan_orientation);
  if (line->options_panel) window.ShowOptionsPanel(true);
  window.show();

  if (line->live) {
    window.ConnectLive({line->left_spec, line->right_spec, line->rig, {}});
    return QApplication::exec();
  }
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
