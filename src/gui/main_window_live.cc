// MainWindow's live cameras (issue 8): connecting them, recording, and the timer that polls
// their status (kept apart from the assembly in main_window.cc). Nothing here waits on a
// worker: the session's status() and recording() take short locks only.
#include "gui/alert_list.h"
#include "gui/connect_cameras_dialog.h"
#include "gui/live_bar.h"
#include "gui/live_session.h"
#include "gui/live_status_readout.h"
#include "gui/main_window.h"
#include "gui/playback_bar.h"
#include "gui/settings.h"
#include "gui/status_readout.h"
#include "gui/video_view.h"

#include <optional>

#include <QDateTime>
#include <QDir>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>

namespace lookout::gui {

LiveSession* MainWindow::live() const { return qobject_cast<LiveSession*>(current_); }

QString MainWindow::live_status_text() const { return live_status_->text(); }

QWidget* MainWindow::OpenConnectDialog() {
  auto* dialog = new ConnectCamerasDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  if (const LiveSession* cameras = live()) dialog->SetConnection(cameras->connection());
  connect(dialog, &ConnectCamerasDialog::ConnectRequested, this, &MainWindow::ConnectLive);
  dialog->show();
  return dialog;
}

void MainWindow::ConnectLive(const LiveConnection& connection) {
  statusBar()->showMessage(
      tr("Starting the cameras %1 | %2…").arg(connection.left, connection.right));
  if (pending_) Retire(pending_);
  QSettings().setValue(settings::kLiveRig, connection.rig_path);
  LiveConnection with_nav = connection;
  with_nav.nav_inputs = navigation_.inputs;
  auto* session = new LiveSession(with_nav, {}, this);
  pending_ = session;
  AttachLive(session);
  session->SetOptions(options_);
  StartNmeaOutput(session);
  session->Start();
}

void MainWindow::AttachLive(LiveSession* s) {
  AttachCommon(s);
  connect(
      s, &LiveSession::Opened, this,
      [this, s](const LiveSummary& summary) { OnLiveOpened(s, summary); }, Qt::QueuedConnection);
}

void MainWindow::OnLiveOpened(LiveSession* session, const LiveSummary& summary) {
  if (session != pending_) return;
  MakeCurrent(session);
  summary_ = RecordingSummary();  // no recording on screen
  const LiveConnection& c = summary.connection;
  setWindowTitle(tr("Live — Lookout"));
  status_->SetRecording(tr("live"), tr("left: %1\nright: %2\nrig: %3 (%4×%5 px)")
                                        .arg(c.left, c.right, QDir::toNativeSeparators(c.rig_path))
                                        .arg(summary.width_px)
                                        .arg(summary.height_px));
  live_bar_->SetConnection(c);
  alert_list_->SetTimeFormatter([session](double live_s) {  // the wall clock, live
    return session->WallTime(live_s).toString(QStringLiteral("HH:mm:ss"));
  });
  video_->SetPlaceholder(tr("Waiting for the cameras…"));
  emit LiveOpened();
}

void MainWindow::SetLiveMode(bool on) {
  // Playing, seeking and stepping mean nothing live: the bar and the menu give way.
  bar_->setVisible(!on);
  if (auto* playback_menu = qobject_cast<QMenu*>(play_action_->parent())) {
    playback_menu->menuAction()->setEnabled(!on);
  }
  live_bar_->setVisible(on);
  live_bar_->ShowRecording(nullptr);
  recording_dir_.clear();
  if (on) {
    live_timer_.start();
    return;
  }
  live_timer_.stop();
  live_status_->Clear();
  video_->SetLostNote(true, QString());
  video_->SetLostNote(false, QString());
  video_->SetPlaceholder(tr("No recording open.\nFile ▸ Open recording… (Ctrl+O)"));
}

void MainWindow::StartRecording(const QString& dir) {
  LiveSession* session = live();
  if (!session) {
    statusBar()->showMessage(tr("Connect the cameras first (File ▸ Connect cameras…)"), 5000);
    return;
  }
  recording_dir_ = dir.isEmpty()
                       ? NewRecordingDir(DefaultRecordingsParent(), QDateTime::currentDateTime())
                       : dir;
  session->StartRecording(recording_dir_);
  statusBar()->showMessage(tr("Recording into %1").arg(QDir::toNativeSeparators(recording_dir_)),
                           5000);
}

void MainWindow::StopRecording() {
  if (LiveSession* session = live()) session->StopRecording();
}

void MainWindow::PollLive() {
  LiveSession* session = live();
  if (!session) return;
  if (const std::optional<LiveStatus> status = session->status()) {
    const WallClock wall = [session](double live_s) { return session->WallTime(live_s); };
    live_status_->Show(*status, wall);
    video_->SetLostNote(true, LostCameraNote(status->cameras[0], wall));
    video_->SetLostNote(false, LostCameraNote(status->cameras[1], wall));
    if (!shown_) {  // no frame yet: say what each camera is doing, where the video will be
      video_->SetPlaceholder(tr("Waiting for the cameras…\n\n%1\n%2")
                                 .arg(DescribeCamera(status->cameras[0], wall),
                                      DescribeCamera(status->cameras[1], wall)));
    }
  }
  const std::optional<RecorderStatus> recording = session->recording();
  const bool on = recording && recording->recording;
  live_bar_->ShowRecording(on ? &*recording : nullptr);
  // Reported once per recording started here, when its files are closed.
  if (on || !recording || recording_dir_.isEmpty() ||
      QString::fromStdString(recording->dir) != recording_dir_) {
    return;
  }
  const QString why = QString::fromStdString(recording->stopped_because);
  if (why.isEmpty() && !session->recording_closed()) return;  // still writing what is queued
  const QString dir = recording_dir_;
  recording_dir_.clear();
  if (why.isEmpty()) {
    statusBar()->showMessage(tr("Recorded %1 frames (%2 s) into %3")
                                 .arg(recording->frames_written)
                                 .arg(recording->elapsed_s, 0, 'f', 1)
                                 .arg(QDir::toNativeSeparators(dir)),
                             10000);
  } else {
    // It stopped by itself (the writer has closed the files): let the session drop it.
    session->StopRecording();
    ReportError(tr("Recording stopped: %1").arg(why));
  }
  emit RecordingFinished(dir, why);
}

}  // namespace lookout::gui
