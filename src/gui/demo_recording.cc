#include "gui/demo_recording.h"

#include "core/io/recording.h"
#include "core/sim/scenario.h"
#include "core/sim/simulate.h"
#include "core/util/check.h"
#include "core/util/resources.h"
#include "core/util/yaml_fields.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

#include <QEventLoop>
#include <QProgressDialog>
#include <QTimer>

namespace lookout::gui {
namespace fs = std::filesystem;

QString DemoRecordingDir() {
  return QString::fromStdString((fs::path(UserDataDir()) / "demo").string());
}

bool RecordingExists(const QString& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir.toStdString()) / recording_files::kInfo, ec);
}

namespace {

// The demo recording was rendered from the bundled scenario as it is now.
bool DemoIsCurrent(const fs::path& dir) {
  try {
    return ReadTextFile((dir / recording_files::kScenario).string(), "the demo's scenario") ==
           LoadScenario(ResourcePath("scenarios/demo.yaml")).yaml_text;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

DemoResult EnsureDemoRecording(QWidget* parent) {
  DemoResult result;
  fs::path final_dir;
  try {
    final_dir = fs::path(DemoRecordingDir().toStdString());
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
    return result;
  }
  result.dir = QString::fromStdString(final_dir.string());
  if (RecordingExists(result.dir)) {
    if (DemoIsCurrent(final_dir)) {
      result.ok = true;
      return result;
    }
    // Rendered from an older demo.yaml (before AIS, say): rendered again, so a new user meets
    // what the README describes.
    std::error_code ec;
    fs::remove_all(final_dir, ec);
  }

  const fs::path partial_dir = final_dir.string() + ".partial";
  std::error_code ec;
  fs::remove_all(partial_dir, ec);  // left by an earlier run that was killed

  // Shared with the worker: progress as atomics the GUI polls, so the worker never waits on
  // the GUI thread and nothing is posted to a dialog that may be gone.
  std::atomic<bool> cancel{false};
  std::atomic<bool> finished{false};
  std::atomic<std::int64_t> done{0};
  std::atomic<std::int64_t> total{0};
  std::string error;  // written by the worker before `finished`, read after join

  QProgressDialog dialog(QObject::tr("Generating the demo recording…\n%1")
                             .arg(QString::fromStdString(final_dir.string())),
                         QObject::tr("Cancel"), 0, 0, parent);
  dialog.setWindowTitle(QObject::tr("Lookout"));
  dialog.setWindowModality(Qt::ApplicationModal);
  dialog.setMinimumDuration(0);
  dialog.setAutoClose(false);
  dialog.setAutoReset(false);
  dialog.setMinimumWidth(420);
  QObject::connect(&dialog, &QProgressDialog::canceled, [&cancel] { cancel.store(true); });
  dialog.show();

  std::thread worker([&] {
    try {
      const Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
      SimulateRecording(scenario, partial_dir.string(), SimulateOptions{},
                        [&](std::int64_t frames_done, std::int64_t frames_total) {
                          done.store(frames_done);
                          total.store(frames_total);
                          return !cancel.load();
                        });
    } catch (const std::exception& e) {
      error = e.what();
    }
    finished.store(true);
  });

  QEventLoop loop;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (dialog.wasCanceled()) cancel.store(true);
    const std::int64_t n = total.load();
    if (n > 0 && !cancel.load()) {
      dialog.setMaximum(static_cast<int>(n));
      dialog.setValue(static_cast<int>(std::min(done.load(), n)));
      dialog.setLabelText(
          QObject::tr("Generating the demo recording…\nframe %1 of %2").arg(done.load()).arg(n));
    }
    if (cancel.load()) dialog.setLabelText(QObject::tr("Cancelling…"));
    if (finished.load()) loop.quit();
  });
  poll.start(50);
  loop.exec();
  worker.join();
  const bool cancelled = cancel.load();
  dialog.disconnect();  // closing a QProgressDialog emits canceled()
  dialog.close();

  if (cancelled) {
    result.cancelled = true;
  } else if (!error.empty()) {
    result.error =
        QObject::tr("Cannot generate the demo recording in %1: %2")
            .arg(QString::fromStdString(final_dir.string()), QString::fromStdString(error));
  } else {
    // A folder without recording.yaml where the demo belongs is debris: replace it.
    fs::remove_all(final_dir, ec);
    fs::rename(partial_dir, final_dir, ec);
    if (ec || !RecordingExists(result.dir)) {
      result.error = QObject::tr("Cannot move the demo recording into place at %1: %2")
                         .arg(result.dir, QString::fromStdString(ec.message()));
    } else {
      result.ok = true;
    }
  }
  if (!result.ok) {
    fs::remove_all(partial_dir, ec);
    result.dir.clear();
  }
  return result;
}

}  // namespace lookout::gui
