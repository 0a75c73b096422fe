#pragma once

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <memory>

class QTimer;

namespace lookout {
class RecordingReader;
struct StereoFrame;
}  // namespace lookout

namespace lookout::gui {

// What the window needs to know about an opened recording.
struct RecordingSummary {
  QString dir;
  QString source;  // recording.yaml "source"
  qint64 frame_count = 0;
  double fps = 0.0;
  int width_px = 0;
  int height_px = 0;
  QStringList warnings;  // what the reader repaired when opening (a rebuilt index, ...)
};

// One decoded pair, converted for display on the reading thread.
struct DisplayFrame {
  qint64 index = -1;
  double time_s = 0.0;  // left capture time, seconds from the start of the recording
  QImage left;          // Format_RGB32
  QImage right;
};

// Builds a DisplayFrame (deep copies of both images) from a decoded pair, numbered `index`.
std::shared_ptr<const DisplayFrame> MakeDisplayFrame(const StereoFrame& frame, qint64 index);

// Reads a recording on the thread it lives on (move it to a QThread) and paces playback.
// Control it only through queued calls (QMetaObject::invokeMethod(..., Qt::QueuedConnection))
// or the thread-safe RequestSeek(); results leave through queued signals.
//
// Flow control: at most one frame is in flight to the GUI. The receiver calls FrameConsumed()
// (queued) when it has taken a frame; a playback tick that finds a frame still in flight is
// skipped, so a slow GUI slows playback instead of queueing frames without bound. In fast mode
// (as fast as possible, for screenshots and tests) the next frame is read as soon as the
// previous one was consumed.
class RecordingPlayer : public QObject {
  Q_OBJECT

 public:
  explicit RecordingPlayer(QObject* parent = nullptr);
  ~RecordingPlayer() override;

  // Thread-safe. Seeks to `index`; calls made faster than frames decode collapse into the
  // newest one (slider drags).
  void RequestSeek(qint64 index);

 public slots:
  // Opens `dir`, replacing the current recording only on success, and shows its first frame.
  void Open(const QString& dir);
  // Closes the current recording.
  void CloseRecording();
  void Play();
  void Pause();
  // Moves `delta` frames (+1 next, -1 previous) and pauses.
  void Step(int delta);
  // Fast mode ignores the recording's frame rate.
  void SetFastMode(bool fast);
  // The receiver has taken the frame last emitted.
  void FrameConsumed();

 signals:
  void Opened(const lookout::gui::RecordingSummary& summary);
  void FrameReady(std::shared_ptr<const lookout::gui::DisplayFrame> frame);
  void PlayingChanged(bool playing);
  // Playback or a step ran past the last frame.
  void EndReached();
  // A recording that does not open, a frame that fails to decode. Playback pauses.
  void ErrorOccurred(const QString& message);

 private slots:
  void OnTick();
  void ProcessSeek();

 private:
  // Reads the next frame and emits it; false at the end or on an error.
  bool EmitNext();
  bool EmitAt(qint64 index);
  void Emit(const StereoFrame& frame, qint64 expected_index);
  void SetPlaying(bool playing);
  void UpdateTimer();

  std::unique_ptr<RecordingReader> reader_;
  RecordingSummary summary_;
  QTimer* timer_ = nullptr;
  qint64 current_index_ = -1;
  int in_flight_ = 0;
  bool playing_ = false;
  bool fast_ = false;
  std::atomic<qint64> pending_seek_{-1};
  std::atomic<bool> seek_posted_{false};
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(lookout::gui::RecordingSummary)
Q_DECLARE_METATYPE(std::shared_ptr<const lookout::gui::DisplayFrame>)
