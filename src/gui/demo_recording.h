#pragma once

#include <QString>

class QWidget;

namespace lookout::gui {

// Where the bundled demo recording lives: UserDataDir() + "/demo".
QString DemoRecordingDir();

// True when `dir` holds a complete recording (its recording.yaml exists).
bool RecordingExists(const QString& dir);

struct DemoResult {
  QString dir;  // the demo recording; empty unless ok
  bool ok = false;
  bool cancelled = false;
  QString error;  // why not ok, when not cancelled
};

// Returns the demo recording, first generating it from resources/scenarios/demo.yaml when it is
// missing. Generation runs on a worker thread behind a modal QProgressDialog (parent `parent`)
// whose Cancel stops the simulator through its progress callback. It writes into
// "<dir>.partial" and renames that to <dir> only when complete, so a cancel, an error or a kill
// never leaves a half recording that looks whole; the partial folder is removed.
DemoResult EnsureDemoRecording(QWidget* parent);

}  // namespace lookout::gui
