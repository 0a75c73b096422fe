// The display while it plays a recording (issue 6's speed figures): `display_bench RECORDING
// [SECONDS] [--no-plan]` under a real X server (xvfb-run) opens the recording in the
// MainWindow, plays it at its own rate for SECONDS (default 10) and prints the frames processed
// and presented per second, frames dropped, latency from the source to the screen, and how late
// the GUI thread's event loop ran (99th percentile and maximum), then how fast the whole
// window can repaint. Measured, never asserted.
// --no-plan hides the plan view's dock, to see what the plan view costs the GUI thread. (As a
// QOpenGLWidget it made Qt compose the whole window through OpenGL on every repaint, slow on
// software OpenGL; it now renders offscreen and paints a picture, src/gui/plan_view.h.)
#include "gui/event_loop_probe.h"
#include "gui/main_window.h"
#include "gui/palette.h"
#include "gui/plan_view.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <QApplication>
#include <QDockWidget>
#include <QTimer>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: display_bench RECORDING [SECONDS] [--no-plan]\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  lookout::gui::ApplyPalette(lookout::gui::Palette::kDay);
  lookout::gui::MainWindow window;
  window.SetErrorDialogsEnabled(false);
  window.resize(1600, 900);
  const bool no_plan = argc > 3 && std::string(argv[3]) == "--no-plan";
  if (no_plan) window.findChild<QDockWidget*>(QStringLiteral("plan_dock"))->hide();
  window.show();

  int processed = 0, presented = 0;
  std::vector<double> latency_ms;
  QObject::connect(&window, &lookout::gui::MainWindow::FrameProcessed,
                   [&](qint64) { ++processed; });
  QObject::connect(&window, &lookout::gui::MainWindow::FrameShown, [&](qint64) {
    ++presented;
    const auto* frame = window.shown_frame();
    latency_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame->read_at)
            .count());
  });
  QObject::connect(&window, &lookout::gui::MainWindow::RecordingOpened, [&] {
    QTimer::singleShot(1000, [&] {  // let the first frame and the views settle
      processed = presented = 0;
      latency_ms.clear();
      window.event_loop_probe()->Reset();
      window.Play();
      QTimer::singleShot(static_cast<int>(seconds * 1000), [&] { QCoreApplication::quit(); });
    });
  });
  QObject::connect(&window, &lookout::gui::MainWindow::ErrorReported, [](const QString& message) {
    std::fprintf(stderr, "error: %s\n", qPrintable(message));
    QCoreApplication::exit(1);
  });
  window.OpenRecording(QString::fromLocal8Bit(argv[1]));
  const int code = QApplication::exec();
  if (code != 0) return code;
  const lookout::gui::EventLoopProbe* probe = window.event_loop_probe();
  std::sort(latency_ms.begin(), latency_ms.end());
  const auto& summary = window.summary();
  std::printf("%s: %dx%d at %.0f fps, played %.0f s%s\n", qPrintable(summary.dir), summary.width_px,
              summary.height_px, summary.fps, seconds, no_plan ? ", plan view hidden" : "");
  std::printf(
      "  processed %.1f fps, presented %.1f fps, dropped %lld\n", processed / seconds,
      presented / seconds,
      static_cast<long long>(window.shown_frame() ? window.shown_frame()->dropped_frames : 0));
  if (!latency_ms.empty()) {
    std::printf("  latency source->screen: median %.0f ms, p95 %.0f ms\n",
                latency_ms[latency_ms.size() / 2], latency_ms[latency_ms.size() * 95 / 100]);
  }
  if (window.shown_frame() && window.shown_frame()->result) {
    std::printf("  pipeline last frame: %.0f ms\n", window.shown_frame()->result->times.total_ms);
  }
  std::printf("  GUI event loop lateness: p99 %.1f ms, max %.1f ms (%zu samples of %d ms)\n",
              probe->QuantileMs(0.99), probe->MaxMs(), probe->samples(), probe->interval_ms());

  // How fast the whole window can repaint: the last frame presented again (video, overlays,
  // table, the plan's targets rebuilt and rendered) and painted at once.
  window.Pause();
  constexpr int kRepaints = 40;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRepaints; ++i) {
    if (window.shown_frame() && window.shown_frame()->result) {
      window.plan_view()->SetTargets(window.shown_frame()->result->targets);
    }
    window.PresentNow();
    window.repaint();
  }
  const double repaint_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      kRepaints;
  std::printf("  whole-window repaint: %.1f ms, %.0f fps possible\n", repaint_ms,
              1000.0 / repaint_ms);
  return 0;
}
