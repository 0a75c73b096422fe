#pragma once

#include "gui/alert_marks.h"
#include "gui/display_frame.h"
#include "gui/navigation_dialog.h"
#include "gui/palette.h"
#include "gui/playback_session.h"

#include <memory>
#include <utility>
#include <vector>

#include <QMainWindow>
#include <QString>
#include <QTimer>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;

namespace lookout::gui {

class AlertList;
class AlertSound;
class EventLoopProbe;
class LiveBar;
class LiveSession;
class LiveStatusReadout;
struct LiveConnection;
struct LiveSummary;
class OptionsPanel;
class PlanView;
class PlaybackBar;
class RecentRecordings;
class StatusReadout;
class TargetSelection;
class TargetTable;
class VideoView;

// The watch officer's display. Assembles the video view with its overlays, the plan view, the
// target table and the alert list (docks), the playback bar (the live bar while live), menus
// and status bar, and connects them to the session on screen: the PlaybackSession of the open
// recording or the LiveSession of the connected cameras (main_window_live.cc). Results arrive
// queued from the worker threads; the window keeps the newest and presents it at most every
// kPresentIntervalMs. The alerts (main_window_alerts.cc) show in the list, in the views (the
// alerted target flashing until acknowledged) and as tones.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  static constexpr int kPresentIntervalMs = 20;
  // How often the live status (cameras, pairing, recording) is polled.
  static constexpr int kLiveStatusIntervalMs = 250;
  // Half the period of the alert flash (about 1 Hz, IEC 62923-1).
  static constexpr int kFlashHalfPeriodMs = 500;

  // `factory` builds the processing per recording; empty: the recording's own
  // (MakeRecordingAnalyzer). Tests pass stand-ins.
  explicit MainWindow(PlaybackSession::AnalyzerFactory factory = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a recording directory asynchronously: RecordingOpened() or ErrorReported() follows;
  // on failure the recording open before stays.
  void OpenRecording(const QString& dir);
  // Connects live cameras asynchronously (main_window_live.cc): LiveOpened() or
  // ErrorReported() follows; once their rig loaded and they started, they replace what was on
  // screen. The rig is remembered (settings::kLiveRig).
  void ConnectLive(const LiveConnection& connection);
  // Starts recording the live cameras into `dir` (empty: a new folder of
  // DefaultRecordingsParent() named by the time); StopRecording() ends it. Both only ask the
  // source thread: RecordingFinished() follows once the files are closed.
  void StartRecording(const QString& dir = {});
  void StopRecording();
  // Unpaced playback: every frame processed, as fast as possible (screenshots, tests).
  void SetFastPlayback(bool fast);
  // Playing stops right after frame `index` (screenshots).
  void PauseAfter(qint64 index);
  // When false, errors go only to the status bar and ErrorReported() (no message box).
  void SetErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }
  // Window geometry, docks and view settings from QSettings / into it.
  // View ▸ Levelled video (Fig. 7-1b).
  void SetLevelledVideo(bool levelled);
  // "head", "north" or "course", as View > Plan orientation.
  void SetPlanOrientation(const QString& orientation);
  void RestoreLayout();
  void SaveLayout() const;
  // Shows the newest frame now and renders the plan view: call before grabbing the window.
  void PresentNow();

  VideoView* video_view() const { return video_; }
  PlanView* plan_view() const { return plan_; }
  TargetTable* target_table() const { return table_; }
  OptionsPanel* options_panel() const { return options_panel_; }
  AlertList* alert_list() const { return alert_list_; }
  AlertSound* alert_sound() const { return sound_; }
  // Keeps the alert flash in its lit phase (screenshots: the grab shows the alert colours).
  void HoldAlertFlash(bool hold);
  // What the views show of the targets' alerts now (flashing, CPA points, suppressed).
  const TargetAlertMarks& alert_marks() const { return marks_; }
  // The status bar's sound note: empty while sound works, else "Sound off: <why>".
  QString sound_status_text() const;
  // The Options panel's dock, hidden at first (View ▸ Options).
  void ShowOptionsPanel(bool show);
  TargetSelection* selection() const { return selection_; }
  EventLoopProbe* event_loop_probe() const { return probe_; }
  // The frame on screen, and the newest one received (may be newer, until presented).
  const DisplayFrame* shown_frame() const { return shown_.get(); }
  const RecordingSummary& summary() const { return summary_; }
  // The live session on screen, or null (then a recording is, or nothing).
  LiveSession* live() const;
  // The status bar's live figures, uncut (empty unless live).
  QString live_status_text() const;
  bool playing() const { return playing_; }
  QString last_error() const { return last_error_; }
  // The rig applied from a calibration wizard (empty: each recording's own calibration.yaml).
  QString applied_rig() const { return applied_rig_; }

 public slots:
  void Play();
  void Pause();
  void TogglePlay();
  void Step(int delta);
  void ChooseRecording();
  void SetPalette(lookout::gui::Palette palette);
  // Status bar and, when dialogs are enabled, a non-modal message box; emits ErrorReported().
  void ReportError(const QString& message);
  // Tools ▸ Calibrate camera pair… and Tools ▸ Hull points…: non-modal wizards on the open
  // recording; they return what they opened.
  QWidget* OpenCameraPairWizard();
  QWidget* OpenHullPointsWizard();
  // File ▸ Connect cameras…: non-modal; Connect calls ConnectLive().
  QWidget* OpenConnectDialog();
  // Tools ▸ Navigation and bridge network…: non-modal; OK applies (main_window_navigation.cc).
  QWidget* OpenNavigationDialog();
  // The bridge network from now on: the output for this and every later session, the inputs
  // for live cameras (connected again when they are running and the inputs changed).
  void ApplyNavigation(const lookout::gui::NavigationSettings& settings);
  // Every recording is processed with the rig file `rig_path` from now on, instead of its own
  // calibration.yaml; the open recording is opened again with it.
  void ApplyRig(const QString& rig_path);
  // Alerts ▸ Acknowledge (the selected alert, else the first unacknowledged), Acknowledge all,
  // Silence; and the target table's suppress/allow: sent to the processing thread.
  void SendAlertCommand(const lookout::AlertCommand& command);

 signals:
  void RecordingOpened(const QString& dir);
  void LiveOpened();
  // A recording of the live cameras was closed: asked to stop (`why` empty) or stopped by
  // itself (a full disk, a write error: `why` says so).
  void RecordingFinished(const QString& dir, const QString& why);
  void FrameProcessed(qint64 index);  // a result arrived
  void FrameShown(qint64 index);      // ... and is on screen
  void PlayingChanged(bool playing);
  void EndReached();
  void ErrorReported(const QString& message);
  void TargetAcquired(int id);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void CreateWidgets();
  void CreateMenus();  // main_window_menus.cc
  // main_window_alerts.cc: the alert dock, sound and flash timer; the Alerts menu.
  void CreateAlertWidgets();
  void CreateAlertMenu();
  // Shows `alerts` in the list and the views and sounds them; the plan is rendered by the
  // caller (Present) or here when `render_plan`.
  void ShowAlerts(const AlertSnapshot& alerts, bool render_plan);
  void OnAlertsChanged(AnalysisSession* session, std::shared_ptr<const AlertSnapshot> alerts);
  void ClearAlerts();
  void FlashTick();
  void ApplyAlertOptions();  // silence time, guard zone: from options_
  void ConnectViews();
  // The signals every session has (frames, errors, acquisition, the end); Attach() adds a
  // recording's, AttachLive() a live session's.
  void AttachCommon(AnalysisSession* session);
  void Attach(PlaybackSession* session);
  void AttachLive(LiveSession* session);
  // `session` opened: it replaces the one on screen, whose views are cleared.
  void MakeCurrent(AnalysisSession* session);
  void OnOpened(PlaybackSession* session, const RecordingSummary& summary);
  void OnLiveOpened(LiveSession* session, const LiveSummary& summary);
  void OnFrame(AnalysisSession* session, std::shared_ptr<const DisplayFrame> frame);
  void OnTargetAcquired(int id, const QPointF& left_px);
  void Present();
  // Stops `session` and deletes it once its threads have ended.
  void Retire(AnalysisSession* session);
  // The recording on screen, or null (live, or nothing).
  PlaybackSession* playback() const;
  void SetLiveMode(bool live);
  // The session's NMEA output as navigation_ says; a failure is reported.
  void StartNmeaOutput(AnalysisSession* session);
  // Inputs and output status of the current session, for the navigation dialog.
  QString NavigationStatus() const;
  // The live status timer: status bar, live bar, the video's waiting text, recorder stops.
  void PollLive();

  PlaybackSession::AnalyzerFactory factory_;
  AnalysisSession* current_ = nullptr;  // the recording or the cameras on screen
  AnalysisSession* pending_ = nullptr;  // being opened
  bool fast_ = false;
  bool error_dialogs_ = true;
  bool playing_ = false;
  RecordingSummary summary_;
  QString last_error_;
  QString applied_rig_;
  NavigationSettings navigation_;  // the bridge network every session gets

  std::shared_ptr<const DisplayFrame> newest_;
  std::shared_ptr<const DisplayFrame> shown_;
  QTimer present_timer_;

  TargetSelection* selection_ = nullptr;
  VideoView* video_ = nullptr;
  PlanView* plan_ = nullptr;
  TargetTable* table_ = nullptr;
  OptionsPanel* options_panel_ = nullptr;
  QDockWidget* options_dock_ = nullptr;
  // The options last applied in the panel; every recording's processing gets them.
  std::shared_ptr<const PipelineOptions> options_;
  PlaybackBar* bar_ = nullptr;
  StatusReadout* status_ = nullptr;
  LiveBar* live_bar_ = nullptr;
  LiveStatusReadout* live_status_ = nullptr;
  QTimer live_timer_;
  QString recording_dir_;  // of the recording started last, until it is reported finished
  EventLoopProbe* probe_ = nullptr;
  RecentRecordings* recent_ = nullptr;
  QAction* acquire_action_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* true_vectors_action_ = nullptr;
  // Menu choices restored from QSettings; their data() is the stored value.
  QActionGroup* layout_group_ = nullptr;
  QActionGroup* range_group_ = nullptr;
  QActionGroup* vector_group_ = nullptr;
  QActionGroup* orientation_group_ = nullptr;
  QActionGroup* palette_group_ = nullptr;
  std::vector<std::pair<const char*, QAction*>> overlay_actions_;  // settings key, action
  QAction* levelled_action_ = nullptr;

  AlertList* alert_list_ = nullptr;
  QDockWidget* alert_dock_ = nullptr;
  AlertSound* sound_ = nullptr;
  QLabel* sound_label_ = nullptr;  // status bar: sound off and why
  QTimer flash_timer_;
  bool flash_on_ = true;
  bool flash_held_ = false;
  TargetAlertMarks marks_;
  // The alerts after a command, shown until a frame processed after it arrives (the frames
  // received before it do not know of it).
  std::shared_ptr<const AlertSnapshot> alerts_after_command_;
};

}  // namespace lookout::gui
