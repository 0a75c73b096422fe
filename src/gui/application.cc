#include "gui/application.h"

#include "gui/demo_recording.h"
#include "gui/palette.h"
#include "gui/player_window.h"
#include "gui/settings.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPixmap>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <cstdio>
#include <memory>
#include <optional>

namespace lookout::gui {
namespace {

// Screenshot mode gives up when the frames have not arrived by then.
constexpr int kScreenshotTimeoutMs = 120 * 1000;

void PrintError(const QString& message) {
  std::fprintf(stderr, "lookout-gui: %s\n", qPrintable(message));
}

struct CommandLine {
  QString recording;   // empty: the demo
  QString screenshot;  // empty: interactive
  int after_frames = 1;
  std::optional<Palette> palette;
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
  parser.addOption(screenshot_option);
  parser.addOption(after_frames_option);
  parser.addOption(palette_option);
  parser.process(app);  // --help, --version and unknown options exit here

  CommandLine line;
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

// Drives the window in screenshot mode: play N frames fast, grab, quit with a code.
void SetUpScreenshot(PlayerWindow* window, const QString& file, int after_frames) {
  window->SetErrorDialogsEnabled(false);
  window->SetFastPlayback(true);
  auto finish = [window, file](const QString& why) {
    if (!why.isEmpty()) {
      PrintError(why);
      QCoreApplication::exit(1);
      return;
    }
    const QPixmap shot = window->grab();
    if (shot.isNull() || !shot.save(file, "PNG")) {
      PrintError(QStringLiteral("cannot write the screenshot %1").arg(file));
      QCoreApplication::exit(1);
      return;
    }
    std::fprintf(stdout, "lookout-gui: saved %s (frame %lld of %lld)\n", qPrintable(file),
                 static_cast<long long>(window->current_frame_index() + 1),
                 static_cast<long long>(window->frame_count()));
    QCoreApplication::exit(0);
  };
  auto frames_shown = std::make_shared<int>(0);
  auto done = std::make_shared<bool>(false);
  // Grab once the reader has confirmed the pause (so the controls show "paused"), from a
  // zero-length timer so the layout settles first. Errors finish at once.
  auto finish_once = [window, finish, done](const QString& why) {
    if (*done) return;
    *done = true;
    if (!why.isEmpty() || !window->playing()) {
      QTimer::singleShot(0, [finish, why] { finish(why); });
      return;
    }
    auto connection = std::make_shared<QMetaObject::Connection>();
    *connection = QObject::connect(window, &PlayerWindow::PlayingChanged, window,
                                   [finish, connection](bool playing) {
                                     if (playing) return;
                                     QObject::disconnect(*connection);
                                     QTimer::singleShot(0, [finish] { finish({}); });
                                   });
  };
  QObject::connect(window, &PlayerWindow::RecordingOpened, window, [window] { window->Play(); });
  QObject::connect(window, &PlayerWindow::FrameShown, window,
                   [window, frames_shown, after_frames, finish_once](qint64) {
                     if (++*frames_shown < after_frames) return;
                     // Queued before the window acknowledges this frame, so the reader
                     // pauses before it would read the next one: the grab shows frame N.
                     window->Pause();
                     finish_once({});
                   });
  QObject::connect(
      window, &PlayerWindow::EndReached, window, [window, after_frames, done, finish_once] {
        if (*done) return;
        PrintError(
            QStringLiteral("the recording ended after %1 frames (asked for %2); grabbing the "
                           "last one")
                .arg(window->frame_count())
                .arg(after_frames));
        finish_once({});
      });
  QObject::connect(window, &PlayerWindow::ErrorReported, window,
                   [finish_once](const QString& message) { finish_once(message); });
  QTimer::singleShot(kScreenshotTimeoutMs, window, [finish_once, after_frames] {
    finish_once(QStringLiteral("timed out waiting for %1 frames").arg(after_frames));
  });
}

}  // namespace

int RunApplication(int argc, char** argv) {
  // When the VTK views land: QSurfaceFormat::setDefaultFormat(
  // QVTKOpenGLNativeWidget::defaultFormat()) goes here, before the QApplication (GUIDE §4).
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

  PlayerWindow window;
  if (screenshot_mode) {
    SetUpScreenshot(&window, line->screenshot, line->after_frames);
  } else {
    window.restoreGeometry(QSettings().value(settings::kWindowGeometry).toByteArray());
    QObject::connect(&app, &QCoreApplication::aboutToQuit, &window, [&window] {
      QSettings().setValue(settings::kWindowGeometry, window.saveGeometry());
    });
  }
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
