#pragma once

#include "core/alert/bridge_alerts.h"
#include "core/io/paced_playback.h"
#include "core/util/latest_slot.h"
#include "gui/display_frame.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <QObject>
#include <QPointF>
#include <QString>

namespace lookout {
class BridgeOutput;
class FrameAnalyzer;
class AnalysisLoop;
struct PipelineOptions;
class StereoRectification;
}  // namespace lookout

namespace lookout::gui {

// The half that a recording's and the live cameras' sessions share (GUIDE §3): the processing
// thread running the core AnalysisLoop on the newest frame of a LatestSlot (which counts
// drops), each result turned into a DisplayFrame on that thread, and the display's commands
// to the pipeline. The derived class's SourceMain() runs on the source thread: it fills the
// slot and runs RunAnalysis(). Signals are emitted on worker threads: connect them queued.
// The derived destructor calls StopAndJoin(), while what SourceMain() uses still exists.
class AnalysisSession : public QObject {
  Q_OBJECT

 public:
  explicit AnalysisSession(QObject* parent = nullptr);
  ~AnalysisSession() override;

  // Starts the source thread: the derived class's Opened() or OpenFailed() follows.
  void Start();
  // Asks both threads to end, without waiting; Finished() follows when they have.
  void RequestStop();

  // Manual acquisition and cancelling, applied by the processing thread between frames.
  void AcquireTarget(const QPointF& left_px);
  void CancelTarget(int id);
  void CancelAllTargets();
  // Acknowledge, silence, suppress alerts (issue 19), applied by the processing thread
  // between frames at the last frame's time; AlertsChanged() follows with the alerts as they
  // are then, so the effect shows at once even while playback is paused.
  void ApplyAlertCommand(const AlertCommand& command);
  // The pipeline options from the next frame on; may be set before the analyzer exists (it
  // gets them once built). Thread-safe, never waits on a frame. Null keeps the current ones.
  void SetOptions(std::shared_ptr<const PipelineOptions> options);
  // Targets and alerts to the bridge (TTM, ALF, ALC, HBT) from the next frame on: an output
  // URL (udp://, tcp-server://) or a file; empty stops. Thread-safe. An empty string, or why
  // it could not be opened (the output is then off).
  QString SetNmeaOutput(const QString& destination);
  // "NMEA out: 120 sentences … -> udp://…", empty without an output. Thread-safe.
  QString nmea_output_summary() const;

 signals:
  void OpenFailed(const QString& message);
  void FrameReady(std::shared_ptr<const lookout::gui::DisplayFrame> frame);
  // A frame that does not decode or does not process.
  void ErrorOccurred(const QString& message);
  // The answer to AcquireTarget(): the new number, or 0 when nothing there can be followed.
  void TargetAcquired(int id, const QPointF& left_px);
  // The alerts after an alert command (the next frame's result carries them too).
  void AlertsChanged(std::shared_ptr<const lookout::AlertSnapshot> alerts);
  void Finished();

 protected:
  // Source thread: hands `analyzer` to the processing loop and runs `publish` under the lock
  // RequestStop() takes, so the source published there is stopped by it. False (and nothing
  // published) when a stop came first.
  bool BeginAnalysis(std::unique_ptr<FrameAnalyzer> analyzer, const std::function<void()>& publish);
  // Source thread, after BeginAnalysis(): runs the processing thread while `produce` fills
  // the slot, then shuts down in order (GUIDE §3): close the slot so the consumer wakes, join.
  void RunAnalysis(const std::function<void()>& produce);
  // The source thread: opens the source, then BeginAnalysis() and RunAnalysis(); emits
  // Finished() last.
  virtual void SourceMain() = 0;
  // RequestStop() and join the source thread (at most one frame's work): derived destructors.
  void StopAndJoin();
  // Called by RequestStop() with the lock held: make the source end soon, without waiting.
  virtual void StopSource() {}
  // Processing thread: each result before it goes to the display (the live alert log).
  virtual void OnResult(const FrameResult& result) { (void)result; }
  // Names what failed in processing messages: the recording's folder, the cameras.
  virtual QString label() const = 0;
  // Processing errors closer together than this, without a good frame between, are not
  // reported again (a live camera of the wrong size fails every frame). 0: report each.
  void SetErrorRepeatInterval(std::chrono::seconds interval) { error_repeat_ = interval; }

  bool stop_requested() const { return stop_.load(); }
  LatestSlot<PlaybackFrame>& slot() { return slot_; }
  // Guards what the derived class publishes against RequestStop() and the GUI's readers.
  std::mutex& mutex() const { return mutex_; }

 private:
  void Deliver(PlaybackFrame&& frame, FrameResult&& result);
  void ReportAnalysisError(const std::string& message);
  void PostCommand(std::function<void(FrameAnalyzer&)> command);

  const StereoRectification* rectification_ = nullptr;  // owned by the analyzer
  mutable std::mutex mutex_;  // guards the pointers below and the derived class's source
  std::unique_ptr<AnalysisLoop> loop_;
  FrameAnalyzer* analyzer_ = nullptr;               // owned by loop_
  std::shared_ptr<const PipelineOptions> options_;  // the last SetOptions()
  // Used by the processing thread; replaced under mutex_ (the summary reads it there too).
  std::shared_ptr<BridgeOutput> nmea_output_;
  mutable std::mutex nmea_mutex_;  // the output's counters, read by the summary
  std::atomic<bool> stop_{false};

  // Processing thread only.
  std::chrono::seconds error_repeat_{0};
  bool failing_ = false;  // the last frame failed
  std::chrono::steady_clock::time_point last_error_at_;

  LatestSlot<PlaybackFrame> slot_;
  std::thread source_thread_;
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(std::shared_ptr<const lookout::AlertSnapshot>)
