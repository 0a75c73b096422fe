#pragma once

#include "core/io/paced_playback.h"
#include "gui/analysis_session.h"

#include <atomic>
#include <functional>
#include <memory>

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QStringList>

namespace lookout {
class FrameAnalyzer;
class RecordingReader;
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
// (core PacedPlayback), the processing thread runs the FrameAnalyzer on the newest frame
// (AnalysisSession: core AnalysisLoop, through a LatestSlot that counts drops). Results and
// events leave as signals emitted on those threads: connect them queued. The GUI thread never
// waits on either thread, except in the destructor, which joins them (at most one frame's work).
class PlaybackSession : public AnalysisSession {
  Q_OBJECT

 public:
  // Builds the processing for an opened recording; runs on the playback thread, may throw.
  using AnalyzerFactory =
      std::function<std::unique_ptr<FrameAnalyzer>(const RecordingReader& recording)>;

  // Start() opens the recording on the playback thread: Opened() or OpenFailed() follows.
  PlaybackSession(const QString& dir, AnalyzerFactory factory, QObject* parent = nullptr);
  ~PlaybackSession() override;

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

  const QString& dir() const { return dir_; }

 signals:
  void Opened(const lookout::gui::RecordingSummary& summary);
  void PlayingChanged(bool playing);
  void EndReached();

 protected:
  void SourceMain() override;  // the playback thread
  void StopSource() override;
  QString label() const override { return dir_; }

 private:
  // Runs `control` on the playback when it exists.
  void WithPlayback(const std::function<void(PacedPlayback&)>& control);

  const QString dir_;
  AnalyzerFactory factory_;

  std::unique_ptr<PacedPlayback> playback_;  // guarded by mutex()
  std::atomic<bool> paced_{true};
  std::atomic<bool> loop_playback_{false};
  std::atomic<double> rate_{1.0};
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(lookout::gui::RecordingSummary)
