#pragma once

#include "core/live/live_stereo_source.h"
#include "gui/analysis_session.h"
#include "gui/live_alert_log.h"
#include "gui/live_recording.h"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QDateTime>
#include <QMetaType>
#include <QString>
#include <QStringList>

namespace lookout {
class BridgeInputs;
class FrameAnalyzer;
class NavFeed;
}  // namespace lookout

namespace lookout::gui {

// The cameras to connect and the rig file they are calibrated by.
struct LiveConnection {
  QString left;  // source specs (core/live/source_spec.h)
  QString right;
  QString rig_path;  // a calibration.yaml
  // Navigation inputs (own ship, AIS, ACN from a central alert display): URLs of
  // core/bridge/endpoint.h; recorded into nav.nmea while recording.
  QStringList nav_inputs;
};

// What the window needs to know once the live cameras started.
struct LiveSummary {
  LiveConnection connection;
  int width_px = 0;  // the rig's image size
  int height_px = 0;
};

// Live stereo cameras and their two threads (GUIDE §3, issue 8): the source thread takes
// frames from a LiveStereoSource (NextFor, so it notices a stop), submits each to the
// recording when one runs, and hands it to the processing thread through the LatestSlot
// (newest wins, drops counted); the processing half is AnalysisSession's, as for a recording.
// The cameras' and the recorder's threads are stopped and joined on the source thread, so
// the GUI thread waits for none of them, except in the destructor (at close).
class LiveSession : public AnalysisSession {
  Q_OBJECT

 public:
  // Builds the processing for the rig file, own ship from `nav` (null without navigation
  // inputs); runs on the source thread, may throw.
  using AnalyzerFactory = std::function<std::unique_ptr<FrameAnalyzer>(
      const std::string& rig, std::shared_ptr<const NavFeed> nav)>;

  // `factory` empty: MakeLiveAnalyzer (attitude from the images). Start() loads the rig and
  // starts the cameras on the source thread: Opened() or OpenFailed() follows.
  LiveSession(const LiveConnection& connection, AnalyzerFactory factory = {},
              QObject* parent = nullptr);
  ~LiveSession() override;

  // Thread-safe, short locks only (the status bar polls it): the cameras and their pairing;
  // nullopt until the cameras started and after they stopped.
  std::optional<LiveStatus> status() const;
  // Wall-clock time of a live-clock time (CameraStatus::since_s).
  QDateTime WallTime(double live_s) const;

  // Recording into `dir` from the next frame on (a recording in progress ends first);
  // thread-safe, never waits. The rig file's contents become its calibration.yaml.
  void StartRecording(const QString& dir);
  void StopRecording();
  // The recording in progress or the last one; nullopt before the first (thread-safe).
  std::optional<RecorderStatus> recording() const { return recording_.status(); }
  // No recording has files open: none started, or the last one is written and closed.
  bool recording_closed() const { return recording_.closed(); }

  const LiveConnection& connection() const { return connection_; }
  // The navigation inputs' status line (BridgeInputs::StatusLine); empty without inputs.
  // Thread-safe.
  QString nav_status() const;
  // Where the day's alert log goes (alerts-yyyy-MM-dd.csv): by default "alerts" in
  // QStandardPaths' AppDataLocation. Set before Start(). While recording, alerts.csv in the
  // recording gets every change too.
  void SetAlertLogDir(const QString& dir);
  QString alert_log_dir() const { return alert_log_dir_; }

 signals:
  void Opened(const lookout::gui::LiveSummary& summary);

 protected:
  void SourceMain() override;
  QString label() const override;
  void OnResult(const FrameResult& result) override;  // the alert log

 private:
  // Takes frames until a stop; `source` is this thread's.
  void Pump(LiveStereoSource* source);
  void ApplyCentralCommands();

  const LiveConnection connection_;
  AnalyzerFactory factory_;

  std::unique_ptr<LiveStereoSource> source_;  // guarded by mutex(); replaced on the source thread
  std::unique_ptr<BridgeInputs> nav_inputs_;  // guarded by mutex(); set on the source thread
  // The wall-clock time of the live clock's zero (LiveStereoSource's epoch, to within the
  // microseconds of its construction); guarded by mutex().
  QDateTime epoch_wall_;
  LiveRecording recording_;
  QString alert_log_dir_;
  std::unique_ptr<LiveAlertLog> alert_log_;  // processing thread only, once started
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(lookout::gui::LiveConnection)
Q_DECLARE_METATYPE(lookout::gui::LiveSummary)
