#include "gui/player_window.h"

#include "gui/palette.h"
#include "gui/settings.h"
#include "gui/stereo_view.h"

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QIcon>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace lookout::gui {
namespace {

enum class Glyph { kPlay, kPause, kStepForward, kStepBackward };

// Media-control icons drawn in the palette's text colour, so they stay visible in the dusk and
// night palettes (the style's stock icons are dark pixmaps).
QIcon MediaIcon(Glyph glyph, const QColor& color) {
  constexpr int kSize = 48;
  QPixmap pixmap(kSize, kSize);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(color);
  const auto triangle = [&p](double left, double right) {  // pointing from left to right
    const QPointF points[] = {{left, 10.0}, {right, 24.0}, {left, 38.0}};
    p.drawPolygon(points, 3);
  };
  switch (glyph) {
    case Glyph::kPlay:
      triangle(14.0, 38.0);
      break;
    case Glyph::kPause:
      p.drawRoundedRect(QRectF(13.0, 10.0, 8.0, 28.0), 1.5, 1.5);
      p.drawRoundedRect(QRectF(27.0, 10.0, 8.0, 28.0), 1.5, 1.5);
      break;
    case Glyph::kStepForward:
      triangle(10.0, 31.0);
      p.drawRoundedRect(QRectF(32.0, 10.0, 6.0, 28.0), 1.5, 1.5);
      break;
    case Glyph::kStepBackward:
      triangle(38.0, 17.0);
      p.drawRoundedRect(QRectF(10.0, 10.0, 6.0, 28.0), 1.5, 1.5);
      break;
  }
  p.end();
  QIcon icon(pixmap);
  // Disabled: the same glyph, faded.
  QPixmap faded(kSize, kSize);
  faded.fill(Qt::transparent);
  QPainter fp(&faded);
  fp.setOpacity(0.35);
  fp.drawPixmap(0, 0, pixmap);
  fp.end();
  icon.addPixmap(faded, QIcon::Disabled);
  return icon;
}

}  // namespace

QString FormatTime(double time_s) {
  if (!std::isfinite(time_s) || time_s < 0.0) time_s = 0.0;
  const auto tenths = static_cast<qint64>(std::llround(time_s * 10.0));
  const qint64 hours = tenths / 36000;
  const qint64 minutes = (tenths / 600) % 60;
  const double seconds = static_cast<double>(tenths % 600) / 10.0;
  const QString mm_ss = QStringLiteral("%1:%2")
                            .arg(minutes, 2, 10, QLatin1Char('0'))
                            .arg(seconds, 4, 'f', 1, QLatin1Char('0'));
  return hours > 0 ? QStringLiteral("%1:%2").arg(hours).arg(mm_ss) : mm_ss;
}

PlayerWindow::PlayerWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Lookout"));
  CreateActions();
  CreateWidgets();

  player_ = new RecordingPlayer;  // no parent: it moves to the worker thread
  player_->moveToThread(&worker_thread_);
  worker_thread_.setObjectName(QStringLiteral("recording-reader"));
  // Every connection crosses threads, so all are queued: neither side ever blocks the other.
  connect(player_, &RecordingPlayer::Opened, this, &PlayerWindow::OnOpened, Qt::QueuedConnection);
  connect(player_, &RecordingPlayer::FrameReady, this, &PlayerWindow::OnFrame,
          Qt::QueuedConnection);
  connect(player_, &RecordingPlayer::PlayingChanged, this, &PlayerWindow::OnPlayingChanged,
          Qt::QueuedConnection);
  connect(player_, &RecordingPlayer::EndReached, this, &PlayerWindow::OnEndReached,
          Qt::QueuedConnection);
  connect(player_, &RecordingPlayer::ErrorOccurred, this, &PlayerWindow::ReportError,
          Qt::QueuedConnection);
  worker_thread_.start();

  UpdateControls();
  QSize size(1280, 640);
  if (const QScreen* screen = QGuiApplication::primaryScreen()) {
    size = size.boundedTo(screen->availableGeometry().size() * 0.9);
  }
  resize(size);
}

PlayerWindow::~PlayerWindow() { StopWorker(); }

void PlayerWindow::CreateActions() {
  // addAction(text) + connect: the addAction overloads taking a slot are deprecated in Qt 6.
  const auto add = [this](QMenu* menu, const QString& text, const QKeySequence& shortcut,
                          void (PlayerWindow::*slot)()) {
    QAction* action = menu->addAction(text);
    action->setShortcut(shortcut);
    connect(action, &QAction::triggered, this, slot);
    return action;
  };
  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  add(file_menu, tr("&Open recording…"), QKeySequence::Open, &PlayerWindow::ChooseRecording);
  file_menu->addSeparator();
  QAction* quit_action = file_menu->addAction(tr("&Quit"));
  quit_action->setShortcut(QKeySequence::Quit);
  connect(quit_action, &QAction::triggered, this, &QWidget::close);

  QMenu* play_menu = menuBar()->addMenu(tr("&Playback"));
  play_action_ = add(play_menu, tr("&Play"), Qt::Key_Space, &PlayerWindow::TogglePlay);
  step_action_ = add(play_menu, tr("Step &forward"), Qt::Key_Right, &PlayerWindow::StepForward);
  step_back_action_ =
      add(play_menu, tr("Step &backward"), Qt::Key_Left, &PlayerWindow::StepBackward);

  QMenu* view_menu = menuBar()->addMenu(tr("&View"));
  QMenu* palette_menu = view_menu->addMenu(tr("&Palette"));
  auto* palette_group = new QActionGroup(this);
  for (const QString& name : PaletteNames()) {
    QAction* action = palette_menu->addAction(name.left(1).toUpper() + name.mid(1));
    action->setCheckable(true);
    action->setChecked(PaletteName(CurrentPalette()) == name);
    palette_group->addAction(action);
    connect(action, &QAction::triggered, this, [name] {
      ApplyPalette(*ParsePalette(name));
      QSettings().setValue(settings::kPalette, name);
    });
  }
}

void PlayerWindow::CreateWidgets() {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(6);

  view_ = new StereoView(central);
  view_->SetPlaceholder(tr("No recording open.\nFile ▸ Open recording… (Ctrl+O)"));
  layout->addWidget(view_, 1);

  auto* controls = new QHBoxLayout;
  const auto make_button = [central](const QString& tip) {
    auto* button = new QToolButton(central);
    button->setToolTip(tip);
    button->setFocusPolicy(Qt::NoFocus);  // Space and arrows belong to the window shortcuts
    button->setAutoRaise(true);
    button->setIconSize(QSize(24, 24));
    return button;
  };
  step_back_button_ = make_button(tr("Step backward (Left)"));
  play_button_ = make_button(tr("Play (Space)"));
  step_button_ = make_button(tr("Step forward (Right)"));
  connect(step_back_button_, &QToolButton::clicked, this, &PlayerWindow::StepBackward);
  connect(play_button_, &QToolButton::clicked, this, &PlayerWindow::TogglePlay);
  connect(step_button_, &QToolButton::clicked, this, &PlayerWindow::StepForward);

  slider_ = new QSlider(Qt::Horizontal, central);
  slider_->setFocusPolicy(Qt::NoFocus);
  slider_->setTracking(true);
  slider_->setRange(0, 0);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) { SeekTo(value); });

  position_label_ = new QLabel(central);
  position_label_->setMinimumWidth(position_label_->fontMetrics().horizontalAdvance(
      QStringLiteral("Frame 000000 / 000000   00:00.0 / 00:00.0")));
  position_label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  controls->addWidget(step_back_button_);
  controls->addWidget(play_button_);
  controls->addWidget(step_button_);
  controls->addWidget(slider_, 1);
  controls->addWidget(position_label_);
  layout->addLayout(controls);
  setCentralWidget(central);

  status_frame_ = new QLabel(this);
  status_time_ = new QLabel(this);
  status_file_ = new QLabel(this);
  status_file_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  for (QLabel* label : {status_frame_, status_time_, status_file_}) {
    label->setContentsMargins(8, 0, 8, 0);
  }
  statusBar()->addPermanentWidget(status_frame_);
  statusBar()->addPermanentWidget(status_time_);
  statusBar()->addPermanentWidget(status_file_);
}

void PlayerWindow::OpenRecording(const QString& dir) {
  statusBar()->showMessage(tr("Opening %1…").arg(QDir::toNativeSeparators(dir)));
  QMetaObject::invokeMethod(
      player_, [player = player_, dir] { player->Open(dir); }, Qt::QueuedConnection);
}

void PlayerWindow::SetFastPlayback(bool fast) {
  QMetaObject::invokeMethod(
      player_, [player = player_, fast] { player->SetFastMode(fast); }, Qt::QueuedConnection);
}

void PlayerWindow::Play() {
  QMetaObject::invokeMethod(player_, &RecordingPlayer::Play, Qt::QueuedConnection);
}

void PlayerWindow::Pause() {
  QMetaObject::invokeMethod(player_, &RecordingPlayer::Pause, Qt::QueuedConnection);
}

void PlayerWindow::TogglePlay() { playing_ ? Pause() : Play(); }

void PlayerWindow::StepForward() {
  QMetaObject::invokeMethod(
      player_, [player = player_] { player->Step(1); }, Qt::QueuedConnection);
}

void PlayerWindow::StepBackward() {
  QMetaObject::invokeMethod(
      player_, [player = player_] { player->Step(-1); }, Qt::QueuedConnection);
}

void PlayerWindow::SeekTo(qint64 index) {
  if (player_) player_->RequestSeek(index);
}

void PlayerWindow::ChooseRecording() {
  QSettings settings;
  const QString start = settings.value(settings::kLastRecordingParent, QDir::homePath()).toString();
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Open a stereo recording (a folder with recording.yaml)"), start);
  if (dir.isEmpty()) return;
  settings.setValue(settings::kLastRecordingParent, QFileInfo(dir).absolutePath());
  OpenRecording(dir);
}

void PlayerWindow::OnOpened(const RecordingSummary& summary) {
  summary_ = summary;
  frame_.reset();
  view_->Clear();
  statusBar()->clearMessage();
  const QString name = QFileInfo(summary.dir).fileName();
  setWindowTitle(tr("%1 — Lookout").arg(name.isEmpty() ? summary.dir : name));
  status_file_->setText(QDir::toNativeSeparators(summary.dir));
  status_file_->setToolTip(tr("%1\nsource: %2\n%3×%4 px at %5 fps")
                               .arg(QDir::toNativeSeparators(summary.dir), summary.source)
                               .arg(summary.width_px)
                               .arg(summary.height_px)
                               .arg(summary.fps));
  if (summary.frame_count == 0) {
    view_->SetPlaceholder(tr("%1 holds no frames.").arg(summary.dir));
  }
  if (!summary.warnings.isEmpty()) {
    statusBar()->showMessage(summary.warnings.join(QStringLiteral("; ")));
  }
  UpdateControls();
  emit RecordingOpened(summary.dir);
}

void PlayerWindow::OnFrame(std::shared_ptr<const DisplayFrame> frame) {
  frame_ = std::move(frame);
  view_->SetImages(frame_->left, frame_->right);  // update(): repaints coalesce
  UpdateControls();
  emit FrameShown(frame_->index);
  // Hand the credit back (the reader decodes the next frame while we paint). After FrameShown,
  // so that a receiver calling Pause() there stops the reader before it reads another frame.
  QMetaObject::invokeMethod(player_, &RecordingPlayer::FrameConsumed, Qt::QueuedConnection);
}

void PlayerWindow::OnPlayingChanged(bool playing) {
  playing_ = playing;
  UpdateControls();
  emit PlayingChanged(playing);
}

void PlayerWindow::OnEndReached() {
  statusBar()->showMessage(tr("End of recording"), 3000);
  emit EndReached();
}

void PlayerWindow::ReportError(const QString& message) {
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

void PlayerWindow::UpdateControls() {
  const bool has_frames = summary_.frame_count > 0;
  const qint64 last = std::max<qint64>(0, summary_.frame_count - 1);
  const qint64 index = current_frame_index();
  for (QWidget* w : {static_cast<QWidget*>(play_button_), static_cast<QWidget*>(step_button_),
                     static_cast<QWidget*>(step_back_button_), static_cast<QWidget*>(slider_)}) {
    w->setEnabled(has_frames);
  }
  for (QAction* a : {play_action_, step_action_, step_back_action_}) a->setEnabled(has_frames);

  const QColor glyph_color = palette().color(QPalette::ButtonText);
  play_button_->setIcon(MediaIcon(playing_ ? Glyph::kPause : Glyph::kPlay, glyph_color));
  step_button_->setIcon(MediaIcon(Glyph::kStepForward, glyph_color));
  step_back_button_->setIcon(MediaIcon(Glyph::kStepBackward, glyph_color));
  play_button_->setToolTip(playing_ ? tr("Pause (Space)") : tr("Play (Space)"));
  play_action_->setText(playing_ ? tr("&Pause") : tr("&Play"));

  {
    const QSignalBlocker blocker(slider_);  // moving the knob here is not a seek request
    slider_->setRange(0, static_cast<int>(std::min<qint64>(last, INT_MAX)));
    slider_->setValue(static_cast<int>(std::clamp<qint64>(index, 0, INT_MAX)));
  }

  const double fps = summary_.fps > 0.0 ? summary_.fps : 0.0;
  const double duration_s = fps > 0.0 ? static_cast<double>(summary_.frame_count) / fps : 0.0;
  const double time_s = frame_ ? frame_->time_s : 0.0;
  // Frames are numbered from 1 on screen (the files number them from 0).
  const QString frame_text = index >= 0 ? tr("Frame %1/%2").arg(index + 1).arg(summary_.frame_count)
                                        : tr("Frame –/%1").arg(summary_.frame_count);
  position_label_->setText(
      QStringLiteral("%1   %2 / %3").arg(frame_text, FormatTime(time_s), FormatTime(duration_s)));
  status_frame_->setText(frame_text);
  status_time_->setText(tr("t = %1 s").arg(time_s, 0, 'f', 2));
}

void PlayerWindow::changeEvent(QEvent* event) {
  QMainWindow::changeEvent(event);
  if (event->type() == QEvent::PaletteChange && play_button_) UpdateControls();
}

void PlayerWindow::StopWorker() {
  if (!player_) return;
  worker_thread_.quit();
  worker_thread_.wait();
  delete player_;  // safe: its thread has finished
  player_ = nullptr;
}

}  // namespace lookout::gui
