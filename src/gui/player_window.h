#pragma once

#include "gui/recording_player.h"

#include <QMainWindow>
#include <QString>
#include <QThread>
#include <memory>

class QAction;
class QLabel;
class QSlider;
class QToolButton;

namespace lookout::gui {

class StereoView;

// A plain stereo player until the real display lands: left and right frames side by side,
// play/pause, step, a seek slider, and a status bar with frame i/N, time and file. Frames are
// decoded by a RecordingPlayer on a thread of its own; this window only paints the newest.
class PlayerWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit PlayerWindow(QWidget* parent = nullptr);
  ~PlayerWindow() override;

  // Opens a recording directory asynchronously: RecordingOpened() or ErrorReported() follows.
  void OpenRecording(const QString& dir);
  // Play as fast as frames decode, ignoring the recording's frame rate (screenshots, tests).
  void SetFastPlayback(bool fast);
  // When false, errors go only to the status bar and ErrorReported() (no message box).
  void SetErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

  // The frame on screen: its index (-1 when none), and the view showing it.
  qint64 current_frame_index() const { return frame_ ? frame_->index : -1; }
  qint64 frame_count() const { return summary_.frame_count; }
  bool playing() const { return playing_; }
  const RecordingSummary& summary() const { return summary_; }
  StereoView* view() const { return view_; }
  QString last_error() const { return last_error_; }

 public slots:
  void Play();
  void Pause();
  void TogglePlay();
  void StepForward();
  void StepBackward();
  void SeekTo(qint64 index);
  // Asks for a recording directory with a file dialog.
  void ChooseRecording();
  // Shows `message` in the status bar and, when dialogs are enabled, in a non-modal message
  // box; emits ErrorReported(). The window stays usable.
  void ReportError(const QString& message);

 signals:
  void RecordingOpened(const QString& dir);
  // A frame was handed to the view (after the window state was updated). A receiver that calls
  // Pause() from a direct connection stops playback on exactly this frame.
  void FrameShown(qint64 index);
  // The reader started or stopped playing (after the controls were updated).
  void PlayingChanged(bool playing);
  void EndReached();
  void ErrorReported(const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void CreateActions();
  void CreateWidgets();
  void OnOpened(const RecordingSummary& summary);
  void OnFrame(std::shared_ptr<const DisplayFrame> frame);
  void OnPlayingChanged(bool playing);
  void OnEndReached();
  void UpdateControls();
  void StopWorker();

  QThread worker_thread_;
  RecordingPlayer* player_ = nullptr;  // lives on worker_thread_

  RecordingSummary summary_;
  std::shared_ptr<const DisplayFrame> frame_;  // the newest frame; older ones are dropped
  bool playing_ = false;
  bool error_dialogs_ = true;
  QString last_error_;

  StereoView* view_ = nullptr;
  QToolButton* play_button_ = nullptr;
  QToolButton* step_back_button_ = nullptr;
  QToolButton* step_button_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_label_ = nullptr;
  QLabel* status_frame_ = nullptr;
  QLabel* status_time_ = nullptr;
  QLabel* status_file_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* step_action_ = nullptr;
  QAction* step_back_action_ = nullptr;
};

// "mm:ss.s" (or "h:mm:ss.s" past an hour) for a time in seconds.
QString FormatTime(double time_s);

}  // namespace lookout::gui
