#include "gui/screenshot_mode.h"

#include "gui/main_window.h"

#include <cstdio>
#include <memory>

#include <QCoreApplication>
#include <QPixmap>
#include <QTimer>

namespace lookout::gui {
namespace {

// Screenshot mode gives up when the frames have not arrived by then.
constexpr int kTimeoutMs = 180 * 1000;

void PrintError(const QString& message) {
  std::fprintf(stderr, "lookout-gui: %s\n", qPrintable(message));
}

}  // namespace

void SetUpScreenshot(MainWindow* window, const QString& file, int after_frames) {
  window->SetErrorDialogsEnabled(false);
  window->SetFastPlayback(true);
  window->HoldAlertFlash(true);  // alerted targets in their alert's colour, not dark by chance
  struct State {
    bool done = false;
    bool last_frame_shown = false;
    qint64 shown_index = -1;
  };
  auto state = std::make_shared<State>();
  const auto finish = [window, file, state](const QString& why) {
    if (state->done) return;
    state->done = true;
    // From the event loop, so the layout settles first.
    QTimer::singleShot(0, window, [window, file, why, state] {
      if (!why.isEmpty()) {
        PrintError(why);
        QCoreApplication::exit(1);
        return;
      }
      window->PresentNow();
      const QPixmap shot = window->grab();
      if (shot.isNull() || !shot.save(file, "PNG")) {
        PrintError(QStringLiteral("cannot write the screenshot %1").arg(file));
        QCoreApplication::exit(1);
        return;
      }
      std::fprintf(stdout, "lookout-gui: saved %s (frame %lld of %lld)\n", qPrintable(file),
                   static_cast<long long>(state->shown_index + 1),
                   static_cast<long long>(window->summary().frame_count));
      QCoreApplication::exit(0);
    });
  };
  const auto maybe_finish = [window, state, finish] {
    if (state->last_frame_shown && !window->playing()) finish({});
  };
  QObject::connect(window, &MainWindow::RecordingOpened, window, [window, after_frames] {
    if (after_frames <= 1) return;  // the first frame comes by itself
    window->PauseAfter(after_frames - 1);
    window->Play();
  });
  QObject::connect(window, &MainWindow::FrameShown, window,
                   [state, after_frames, maybe_finish](qint64 index) {
                     state->shown_index = index;
                     if (index >= after_frames - 1) state->last_frame_shown = true;
                     maybe_finish();
                   });
  QObject::connect(window, &MainWindow::PlayingChanged, window,
                   [maybe_finish](bool) { maybe_finish(); });
  QObject::connect(
      window, &MainWindow::EndReached, window, [window, state, after_frames, maybe_finish] {
        PrintError(
            QStringLiteral("the recording ended after %1 frames (asked for %2); grabbing the "
                           "last one")
                .arg(window->summary().frame_count)
                .arg(after_frames));
        state->last_frame_shown = true;
        maybe_finish();
      });
  QObject::connect(window, &MainWindow::ErrorReported, window,
                   [finish](const QString& message) { finish(message); });
  QTimer::singleShot(kTimeoutMs, window, [finish, after_frames] {
    finish(QStringLiteral("timed out waiting for %1 frames").arg(after_frames));
  });
}

}  // namespace lookout::gui
