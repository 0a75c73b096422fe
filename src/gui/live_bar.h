#pragma once

#include "core/live/live_recorder.h"

#include <QDateTime>
#include <QString>
#include <QWidget>

class QLabel;
class QToolButton;

namespace lookout::gui {

struct LiveConnection;

// Where new recordings go: settings::kRecordingsParent, else ~/Lookout/recordings.
QString DefaultRecordingsParent();
// A new recording's folder in `parent`: <yyyyMMdd-HHmmss> of `now`.
QString NewRecordingDir(const QString& parent, const QDateTime& now);
// "12.3 GB" / "850 MB".
QString FormatBytes(uint64_t bytes);

// Under the video while live, in the playback bar's place (seeking and stepping mean nothing
// live): which cameras are connected, Record (into a new folder of DefaultRecordingsParent(),
// or of a folder chosen from the button's menu) and Stop, and while recording its folder,
// elapsed time, frames written and the disk's free space. It only shows state and asks.
class LiveBar : public QWidget {
  Q_OBJECT

 public:
  explicit LiveBar(QWidget* parent = nullptr);

  void SetConnection(const LiveConnection& connection);
  // The recording in progress, from the window's status timer; null: not recording.
  void ShowRecording(const RecorderStatus* status);
  QString recording_text() const;

 signals:
  // Record pressed: a new recording in `parent` (its folder named by the time).
  void RecordRequested(const QString& parent);
  void StopRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void UpdateIcon();
  void ChooseParent();

  QLabel* cameras_ = nullptr;
  QToolButton* record_ = nullptr;
  QLabel* recording_ = nullptr;
  bool recording_now_ = false;
};

}  // namespace lookout::gui
