#pragma once

#include "core/io/paced_playback.h"
#include "core/util/latest_slot.h"
#include "gui/display_frame.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include <QMetaType>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QStringList>

namespace lookout {
class FrameProcessor;
class ProcessingLoop;
struct PipelineOptions;
class RecordingReader;
class StereoRectification;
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

// One open recording and its two threads (GUIDE §3): the playback thread decodes and paces
// (core PacedPlayback), the processing thread runs the FrameProcessor on the newest frame
// (core ProcessingLoop, through a LatestSlot that counts drops). Results and events leave as
// signals emitted on those threads: connect them queued. The GUI thread never waits on
// either thread, except in the destructor, which joins them (at most one frame's work).
class PlaybackSession : public QObject {
  Q_OBJECT

 public:
  // Builds the processing for an opened recording; runs on the playback thread, may throw.
  using ProcessorFactory =
      std::function<std::unique_ptr<FrameProcessor>(const RecordingReader& recording)>;

  PlaybackSession(const QString& dir, ProcessorFactory factory, QObject* parent = nullptr);
  ~PlaybackSession() override;

  // Opens the recording on the playback thread: Opened() or OpenFailed() follows.
  void Start();
  // Asks both threads to end, without waiting; Finished() follows when they have.
  void RequestStop();

  // Controls: thread-safe, applied between frames by the playback thread. Rate, loop and
  // pacing may be set before Opened().
  void Play();
  void Pause();
  void Step(int delta);
  void Seek(qint64 index);
  void SetRate(double rate);
  void SetLoop(bool loop);
  // Unpaced: every frame is processed, as fast as the processing allows (tests, screenshots).
  void SetPaced(bool paced);
  void PauseAfter(qint64 index);
  // Manual acquisition and cancelling, applied by the processing thread between frames.
  void AcquireTarget(const QPointF& left_px);
  void CancelTarget(int id);
  void CancelAllTargets();
  // The pipeline options from the next frame on; may be set before Opened() (the processor
  // gets them once built). Thread-safe, never waits on a frame. Null keeps the current ones.
  void SetOptions(std::shared_ptr<const PipelineOptions> options);

  const QString& dir() const { return dir_; }

 signals:
  void Opened(const lookout::gui::RecordingSummary& summary);
  void OpenFailed(const QString& message);
  void FrameReady(std::shared_ptr<const lookout::gui::DisplayFrame> frame);
  void PlayingChanged(bool playing);
  void EndReached();
  // A frame that does not decode or does not process; playback pauses or skips it.
  void ErrorOccurred(const QString& message);
  // The answer to AcquireTarget(): the new number, or 0 when nothing there can be followed.
  void TargetAcquired(int id, const QPointF& left_px);
  void Finished();

 private:
  void PlaybackThreadMain();
  void Deliver(PlaybackFrame&& frame, FrameResult&& result);
  // Runs `control` on the playback when it exists.
  void WithPlayback(const std::function<void(PacedPlayback&)>& control);
  void PostCommand(std::function<void(FrameProcessor&)> command);

  const QString dir_;
  ProcessorFactory factory_;
  const StereoRectification* rectification_ = nullptr;  // owned by the processor

  std::mutex mutex_;  // guards the pointers below and stop_requested_ against RequestStop()
  bool stop_requested_ = false;
  std::unique_ptr<PacedPlayback> playback_;
  std::unique_ptr<ProcessingLoop> loop_;
  FrameProcessor* processor_ = nullptr;  // owned by loop_
  std::shared_ptr<const PipelineOptions> options_;  // the last SetOptions()
  std::atomic<bool> stop_{false};
  std::atomic<bool> paced_{true};
  std::atomic<bool> loop_playback_{false};
  std::atomic<double> rate_{1.0};

  LatestSlot<PlaybackFrame> slot_;
  std::thread playback_thread_;
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(lookout::gui::RecordingSummary)
