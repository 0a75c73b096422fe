#pragma once

#include "gui/display_frame.h"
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

namespace lookout::gui {

class EventLoopProbe;
class OptionsPanel;
class PlanView;
class PlaybackBar;
class RecentRecordings;
class StatusReadout;
class TargetSelection;
class TargetTable;
class VideoView;

// The watch officer's display. Assembles the video view with its overlays, the plan view and
// the target table (docks), the playback bar, menus and status bar, and connects them to the
// PlaybackSession of the open recording. Results arrive queued from the worker threads; the
// window keeps the newest and presents it at most every kPresentIntervalMs.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  static constexpr int kPresentIntervalMs = 20;

  // `factory` builds the processing per recording; empty: the recording's own
  // (MakeRecordingProcessor). Tests pass stand-ins.
  explicit MainWindow(PlaybackSession::ProcessorFactory factory = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a recording directory asynchronously: RecordingOpened() or ErrorReported() follows;
  // on failure the recording open before stays.
  void OpenRecording(const QString& dir);
  // Unpaced playback: every frame processed, as fast as possible (screenshots, tests).
  void SetFastPlayback(bool fast);
  // Playing stops right after frame `index` (screenshots).
  void PauseAfter(qint64 index);
  // When false, errors go only to the status bar and ErrorReported() (no message box).
  void SetErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }
  // Window geometry, docks and view settings from QSettings / into it.
  // View ▸ Levelled video (Fig. 7-1b).
  void SetLevelledVideo(bool levelled);
  void RestoreLayout();
  void SaveLayout() const;
  // Shows the newest frame now and renders the plan view: call before grabbing the window.
  void PresentNow();

  VideoView* video_view() const { return video_; }
  PlanView* plan_view() const { return plan_; }
  TargetTable* target_table() const { return table_; }
  OptionsPanel* options_panel() const { return options_panel_; }
  // The Options panel's dock, hidden at first (View ▸ Options).
  void ShowOptionsPanel(bool show);
  TargetSelection* selection() const { return selection_; }
  EventLoopProbe* event_loop_probe() const { return probe_; }
  // The frame on screen, and the newest one received (may be newer, until presented).
  const DisplayFrame* shown_frame() const { return shown_.get(); }
  const RecordingSummary& summary() const { return summary_; }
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
  // Every recording is processed with the rig file `rig_path` from now on, instead of its own
  // calibration.yaml; the open recording is opened again with it.
  void ApplyRig(const QString& rig_path);

 signals:
  void RecordingOpened(const QString& dir);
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
  void ConnectViews();
  void Attach(PlaybackSession* session);
  void OnOpened(PlaybackSession* session, const RecordingSummary& summary);
  void OnFrame(PlaybackSession* session, std::shared_ptr<const DisplayFrame> frame);
  void OnTargetAcquired(int id, const QPointF& left_px);
  void Present();
  // Stops `session` and deletes it once its threads have ended.
  void Retire(PlaybackSession* session);

  PlaybackSession::ProcessorFactory factory_;
  PlaybackSession* current_ = nullptr;  // the recording on screen
  PlaybackSession* pending_ = nullptr;  // being opened
  bool fast_ = false;
  bool error_dialogs_ = true;
  bool playing_ = false;
  RecordingSummary summary_;
  QString last_error_;
  QString applied_rig_;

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
  EventLoopProbe* probe_ = nullptr;
  RecentRecordings* recent_ = nullptr;
  QAction* acquire_action_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* true_vectors_action_ = nullptr;
  // Menu choices restored from QSettings; their data() is the stored value.
  QActionGroup* layout_group_ = nullptr;
  QActionGroup* range_group_ = nullptr;
  QActionGroup* vector_group_ = nullptr;
  QActionGroup* palette_group_ = nullptr;
  std::vector<std::pair<const char*, QAction*>> overlay_actions_;  // settings key, action
  QAction* levelled_action_ = nullptr;
};

}  // namespace lookout::gui
