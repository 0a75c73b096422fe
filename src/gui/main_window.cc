#include "gui/main_window.h"

#include "core/pipeline/frame_analyzer.h"
#include "core/pipeline/recording_analyzer.h"
#include "gui/alert_list.h"
#include "gui/event_loop_probe.h"
#include "gui/live_bar.h"
#include "gui/live_session.h"
#include "gui/live_status_readout.h"
#include "gui/options_panel.h"
#include "gui/plan_view.h"
#include "gui/playback_bar.h"
#include "gui/recent_recordings.h"
#include "gui/settings.h"
#include "gui/status_readout.h"
#include "gui/target_rows.h"
#include "gui/target_selection.h"
#include "gui/target_table.h"
#include "gui/video_view.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

namespace lookout::gui {

MainWindow::MainWindow(PlaybackSession::AnalyzerFactory factory, QWidget* parent)
    : QMainWindow(parent), factory_(std::move(factory)) {
  if (!factory_) factory_ = [](const RecordingReader& r) { return MakeRecordingAnalyzer(r); };
  setWindowTitle(tr("Lookout"));
  selection_ = new TargetSelection(this);
  probe_ = new EventLoopProbe(10, this);
  CreateWidgets();
  CreateMenus();
  ConnectViews();
  present_timer_.setSingleShot(true);
  connect(&present_timer_, &QTimer::timeout, this, &MainWindow::Present);
  live_timer_.setInterval(kLiveStatusIntervalMs);
  connect(&live_timer_, &QTimer::timeout, this, &MainWindow::PollLive);
  probe_->Start();

  QSize size(1600, 900);
  if (const QScreen* screen = QGuiApplication::primaryScreen()) {
    size = size.boundedTo(screen->availableGeometry().size() * 0.92);
  }
  resize(size);
}

MainWindow::~MainWindow() {
  // Join the worker threads while the window they report to is still whole.
  for (AnalysisSession* session : findChildren<AnalysisSession*>()) session->RequestStop();
  for (AnalysisSession* session : findChildren<AnalysisSession*>()) delete session;
}

void MainWindow::CreateWidgets() {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(6, 6, 6, 4);
  layout->setSpacing(4);
  video_ = new VideoView(central);
  video_->SetPlaceholder(tr("No recording open.\nFile ▸ Open recording… (Ctrl+O)"));
  bar_ = new PlaybackBar(central);
  live_bar_ = new LiveBar(central);
  live_bar_->hide();  // in the playback bar's place while live
  layout->addWidget(video_, 1);
  layout->addWidget(bar_);
  layout->addWidget(live_bar_);
  setCentralWidget(central);

  plan_ = new PlanView(this);
  auto* plan_dock = new QDockWidget(tr("Plan"), this);
  plan_dock->setObjectName(QStringLiteral("plan_dock"));  // saveState() needs names
  plan_dock->setWidget(plan_);
  addDockWidget(Qt::RightDockWidgetArea, plan_dock);
  // The alert list under the plan, beside the target table: the plan is round and does not
  // need the right side's whole height, the table needs its width for CPA and TCPA.
  CreateAlertWidgets();
  splitDockWidget(plan_dock, alert_dock_, Qt::Vertical);

  table_ = new TargetTable(selection_, this);
  auto* table_dock = new QDockWidget(tr("Targets"), this);
  table_dock->setObjectName(QStringLiteral("targets_dock"));
  table_dock->setWidget(table_);
  addDockWidget(Qt::BottomDockWidgetArea, table_dock);
  // The plan takes the whole right side; the table sits under the video, whose side-by-side
  // pair is wide and low.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({plan_dock}, {620}, Qt::Horizontal);
  resizeDocks({table_dock}, {300}, Qt::Vertical);
  resizeDocks({plan_dock, alert_dock_}, {560, 280}, Qt::Vertical);

  options_panel_ = new OptionsPanel(this);
  options_dock_ = new QDockWidget(tr("Options"), this);
  options_dock_->setObjectName(QStringLiteral("options_dock"));
  options_dock_->setWidget(options_panel_);
  addDockWidget(Qt::LeftDockWidgetArea, options_dock_);
  options_dock_->hide();  // until View ▸ Options; restoreState() remembers it
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);  // shown, it takes the whole left side
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  options_ = options_panel_->applied();
  navigation_ = NavigationSettings::Load();
  ApplyAlertOptions();

  status_ = new StatusReadout(statusBar(), probe_);
  live_status_ = new LiveStatusReadout(statusBar());
}

void MainWindow::ConnectViews() {
  connect(selection_, &TargetSelection::Changed, video_, &VideoView::SetSelectedTarget);
  connect(selection_, &TargetSelection::Changed, this, [this](int id) {
    plan_->SetSelectedTarget(id);
    plan_->Render();
  });
  connect(video_, &VideoView::TargetClicked, selection_, &TargetSelection::Select);
  connect(plan_, &PlanView::TargetClicked, selection_, &TargetSelection::Select);
  connect(video_, &VideoView::AcquireRequested, this, [this](const QPointF& px) {
    acquire_action_->setChecked(false);
    if (!current_) return;
    current_->AcquireTarget(px);
    statusBar()->showMessage(
        tr("Acquiring a target at (%1, %2)…").arg(px.x(), 0, 'f', 0).arg(px.y(), 0, 'f', 0), 4000);
  });
  connect(table_, &TargetTable::CancelRequested, this, [this](int id) {
    if (current_) current_->CancelTarget(id);
  });
  connect(table_, &TargetTable::CancelAllRequested, this, [this] {
    if (current_) current_->CancelAllTargets();
  });
  connect(table_, &TargetTable::SuppressAlertsRequested, this, [this](int id, bool suppress) {
    AlertCommand command;
    command.kind =
        suppress ? AlertCommand::Kind::kSuppressTarget : AlertCommand::Kind::kUnsuppressTarget;
    command.target_id = id;
    SendAlertCommand(command);
  });
  connect(options_panel_, &OptionsPanel::Applied, this,
          [this](std::shared_ptr<const PipelineOptions> options) {
            options_ = std::move(options);
            // Swapped in by the worker at its next frame; nothing here waits on it.
            if (current_) current_->SetOptions(options_);
            if (pending_) pending_->SetOptions(options_);
            ApplyAlertOptions();
            plan_->Render();
            statusBar()->showMessage(tr("Options applied"), 3000);
          });
  connect(bar_, &PlaybackBar::PlayPauseClicked, this, &MainWindow::TogglePlay);
  connect(bar_, &PlaybackBar::StepClicked, this, &MainWindow::Step);
  connect(bar_, &PlaybackBar::SeekRequested, this, [this](qint64 index) {
    if (playback()) playback()->Seek(index);
  });
  connect(bar_, &PlaybackBar::RateChanged, this, [this](double rate) {
    if (playback()) playback()->SetRate(rate);
    QSettings().setValue(settings::kPlaybackRate, rate);
  });
  connect(bar_, &PlaybackBar::LoopChanged, this, [this](bool loop) {
    if (playback()) playback()->SetLoop(loop);
    QSettings().setValue(settings::kPlaybackLoop, loop);
  });
  connect(live_bar_, &LiveBar::RecordRequested, this, [this](const QString& parent) {
    StartRecording(NewRecordingDir(parent, QDateTime::currentDateTime()));
  });
  connect(live_bar_, &LiveBar::StopRequested, this, &MainWindow::StopRecording);
}

void MainWindow::OpenRecording(const QString& dir) {
  statusBar()->showMessage(tr("Opening %1…").arg(QDir::toNativeSeparators(dir)));
  if (pending_) Retire(pending_);
  PlaybackSession::AnalyzerFactory factory = factory_;
  if (!applied_rig_.isEmpty()) {
    factory = [rig = applied_rig_.toStdString()](const RecordingReader& recording) {
      return MakeRecordingAnalyzer(recording, OwnShipSetup{}, rig);
    };
  }
  auto* session = new PlaybackSession(dir, factory, this);
  pending_ = session;
  Attach(session);
  session->SetPaced(!fast_);
  session->SetRate(bar_->rate());
  session->SetLoop(bar_->loop());
  session->SetOptions(options_);
  StartNmeaOutput(session);
  session->Start();
}

void MainWindow::Attach(PlaybackSession* s) {
  // Every signal comes from a worker thread: queued, and ignored once `s` is not current.
  const auto queued = Qt::QueuedConnection;
  AttachCommon(s);
  connect(
      s, &PlaybackSession::Opened, this,
      [this, s](const RecordingSummary& summary) { OnOpened(s, summary); }, queued);
  connect(
      s, &PlaybackSession::PlayingChanged, this,
      [this, s](bool playing) {
        if (s != current_) return;
        playing_ = playing;
        bar_->SetPlaying(playing);
        play_action_->setText(playing ? tr("&Pause") : tr("&Play"));
        emit PlayingChanged(playing);
      },
      queued);
  connect(
      s, &PlaybackSession::EndReached, this,
      [this, s] {
        if (s != current_) return;
        statusBar()->showMessage(tr("End of recording"), 3000);
        emit EndReached();
      },
      queued);
}

void MainWindow::AttachCommon(AnalysisSession* s) {
  const auto queued = Qt::QueuedConnection;
  connect(
      s, &AnalysisSession::OpenFailed, this,
      [this, s](const QString& message) {
        if (s == pending_) pending_ = nullptr;
        Retire(s);
        ReportError(message);
      },
      queued);
  connect(
      s, &AnalysisSession::FrameReady, this,
      [this, s](std::shared_ptr<const DisplayFrame> frame) { OnFrame(s, std::move(frame)); },
      queued);
  connect(
      s, &AnalysisSession::ErrorOccurred, this,
      [this, s](const QString& message) {
        if (s == current_) ReportError(message);
      },
      queued);
  connect(
      s, &AnalysisSession::TargetAcquired, this,
      [this, s](int id, const QPointF& px) {
        if (s == current_) OnTargetAcquired(id, px);
      },
      queued);
  connect(
      s, &AnalysisSession::AlertsChanged, this,
      [this, s](std::shared_ptr<const AlertSnapshot> alerts) {
        OnAlertsChanged(s, std::move(alerts));
      },
      queued);
  connect(
      s, &AnalysisSession::Finished, this,
      [this, s] {
        s->setProperty("finished", true);
        if (s != current_ && s != pending_) s->deleteLater();
      },
      queued);
}

void MainWindow::Retire(AnalysisSession* session) {
  if (!session) return;
  if (session == current_) current_ = nullptr;
  if (session == pending_) pending_ = nullptr;
  session->RequestStop();
  if (session->property("finished").toBool()) session->deleteLater();
}

PlaybackSession* MainWindow::playback() const { return qobject_cast<PlaybackSession*>(current_); }

void MainWindow::MakeCurrent(AnalysisSession* session) {
  Retire(current_);
  current_ = session;
  pending_ = nullptr;
  playing_ = false;
  newest_.reset();
  shown_.reset();
  video_->Clear();
  video_->ResetZoom();
  plan_->SetTargets({});
  plan_->SetAisContacts({});
  plan_->SetOwnShip({}, {});
  ClearAlerts();
  plan_->Render();
  table_->SetTargets({});
  selection_->Select(0);
  status_->Clear();
  probe_->Reset();  // the figures are about playing, not about starting up
  statusBar()->clearMessage();
  SetLiveMode(live() != nullptr);
  if (!session) {
    summary_ = RecordingSummary();
    setWindowTitle(tr("Lookout"));
    status_->SetRecording(QString(), QString());
  }
}

void MainWindow::OnOpened(PlaybackSession* session, const RecordingSummary& summary) {
  if (session != pending_) return;
  MakeCurrent(session);
  summary_ = summary;
  if (!summary.warnings.isEmpty())
    statusBar()->showMessage(summary.warnings.join(QStringLiteral("; ")));
  const QString name = QFileInfo(summary.dir).fileName();
  setWindowTitle(tr("%1 — Lookout").arg(name.isEmpty() ? summary.dir : name));
  status_->SetRecording(summary.dir, tr("%1\nsource: %2\n%3×%4 px at %5 fps")
                                         .arg(QDir::toNativeSeparators(summary.dir), summary.source)
                                         .arg(summary.width_px)
                                         .arg(summary.height_px)
                                         .arg(summary.fps));
  const double duration_s = summary.fps > 0.0 ? summary.frame_count / summary.fps : 0.0;
  bar_->SetRecording(summary.frame_count, duration_s);
  alert_list_->SetTimeFormatter({});  // the recording's time
  bar_->SetPlaying(false);
  if (summary.frame_count == 0) video_->SetPlaceholder(tr("%1 holds no frames.").arg(summary.dir));
  recent_->Add(summary.dir);
  emit RecordingOpened(summary.dir);
}

void MainWindow::OnFrame(AnalysisSession* session, std::shared_ptr<const DisplayFrame> frame) {
  if (session != current_) return;  // a late frame of a recording being closed
  newest_ = std::move(frame);
  alerts_after_command_.reset();  // processed after the command: it knows of it
  status_->CountFrame();
  emit FrameProcessed(newest_->index);
  // Coalesce: one presentation per interval however many frames arrive meanwhile.
  if (!present_timer_.isActive()) present_timer_.start(kPresentIntervalMs);
}

void MainWindow::Present() {
  if (!newest_ || newest_ == shown_) return;
  shown_ = newest_;
  static const std::vector<Target> kNone;
  const std::vector<Target>& targets = shown_->result ? shown_->result->targets : kNone;
  video_->SetFrame(shown_);
  plan_->SetTargets(targets);
  if (shown_->result) {
    plan_->SetOwnShip(shown_->result->own_ship.heading_deg, shown_->result->own_ship.cog_deg);
    plan_->SetAisContacts(shown_->result->ais);
    table_->SetRows(MakeTargetRows(*shown_->result));
  } else {
    plan_->SetAisContacts({});
    table_->SetTargets(targets);
  }
  if (alerts_after_command_) {
    ShowAlerts(*alerts_after_command_, false);
  } else if (shown_->result) {
    const FrameResult& r = *shown_->result;
    ShowAlerts({r.time_s, r.alerts, r.sounding, r.alerts_suppressed}, false);
  }
  plan_->Render();
  bar_->SetPosition(shown_->index, shown_->time_s);
  status_->ShowFrame(*shown_);
  emit FrameShown(shown_->index);
}

void MainWindow::PresentNow() {
  present_timer_.stop();
  Present();
  plan_->Render();
}

void MainWindow::OnTargetAcquired(int id, const QPointF& left_px) {
  if (id > 0) {
    selection_->Select(id);
    statusBar()->showMessage(tr("Manual target %1 acquired").arg(id), 4000);
  } else {
    statusBar()->showMessage(tr("Nothing to follow at (%1, %2): pick an edge of the target")
                                 .arg(left_px.x(), 0, 'f', 0)
                                 .arg(left_px.y(), 0, 'f', 0),
                             6000);
  }
  emit TargetAcquired(id);
}

void MainWindow::ShowOptionsPanel(bool show) {
  options_dock_->setVisible(show);
  if (show) resizeDocks({options_dock_}, {380}, Qt::Horizontal);
}

void MainWindow::SetFastPlayback(bool fast) {
  fast_ = fast;
  if (playback()) playback()->SetPaced(!fast);
  if (auto* opening = qobject_cast<PlaybackSession*>(pending_)) opening->SetPaced(!fast);
}

void MainWindow::PauseAfter(qint64 index) {
  if (playback()) playback()->PauseAfter(index);
}

void MainWindow::Play() {
  if (playback()) playback()->Play();
}

void MainWindow::Pause() {
  if (playback()) playback()->Pause();
}

void MainWindow::TogglePlay() { playing_ ? Pause() : Play(); }

void MainWindow::Step(int delta) {
  if (playback()) playback()->Step(delta);
}

void MainWindow::ChooseRecording() {
  QSettings settings;
  const QString start = settings.value(settings::kLastRecordingParent, QDir::homePath()).toString();
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Open a stereo recording (a folder with recording.yaml)"), start);
  if (dir.isEmpty()) return;
  settings.setValue(settings::kLastRecordingParent, QFileInfo(dir).absolutePath());
  OpenRecording(dir);
}

void MainWindow::SetPalette(Palette palette) {
  ApplyPalette(palette);  // every widget gets a PaletteChange event and redraws
  QSettings().setValue(settings::kPalette, PaletteName(palette));
  for (QAction* action : palette_group_->actions()) {
    if (action->data().toString() == PaletteName(palette)) action->setChecked(true);
  }
}

void MainWindow::ReportError(const QString& message) {
  last_error_ = message;
  statusBar()->showMessage(message);
  emit ErrorReported(message);
  if (!error_dialogs_) return;
  // Not modal: the window stays usable while the message is up.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Lookout"), message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

void MainWindow::ApplyRig(const QString& rig_path) {
  applied_rig_ = rig_path;
  statusBar()->showMessage(tr("Rig %1 applied").arg(QDir::toNativeSeparators(rig_path)), 5000);
  if (LiveSession* cameras = live()) {
    LiveConnection again = cameras->connection();
    again.rig_path = rig_path;
    ConnectLive(again);
  } else if (playback()) {
    OpenRecording(summary_.dir);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Ask the threads to stop now; the destructor joins them (at most one frame's work).
  for (AnalysisSession* session : findChildren<AnalysisSession*>()) session->RequestStop();
  present_timer_.stop();
  live_timer_.stop();
  flash_timer_.stop();
  ClearAlerts();  // silence
  QMainWindow::closeEvent(event);
}

}  // namespace lookout::gui
