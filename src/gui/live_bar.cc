#include "gui/live_bar.h"

#include "gui/display_colors.h"
#include "gui/display_format.h"
#include "gui/live_session.h"
#include "gui/media_icons.h"
#include "gui/settings.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <QToolButton>

namespace lookout::gui {

QString DefaultRecordingsParent() {
  const QString home = QStandardPaths::writableLocation(QStandardPaths::HomeLocation);
  return QSettings()
      .value(settings::kRecordingsParent, QDir(home).filePath(QStringLiteral("Lookout/recordings")))
      .toString();
}

QString NewRecordingDir(const QString& parent, const QDateTime& now) {
  return QDir(parent).filePath(now.toString(QStringLiteral("yyyyMMdd-HHmmss")));
}

QString FormatBytes(uint64_t bytes) {
  const double mb = static_cast<double>(bytes) / (1024.0 * 1024.0);
  return mb >= 1024.0 ? QStringLiteral("%1 GB").arg(mb / 1024.0, 0, 'f', 1)
                      : QStringLiteral("%1 MB").arg(mb, 0, 'f', 0);
}

LiveBar::LiveBar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* live = new QLabel(tr("<b>LIVE</b>"), this);
  cameras_ = new QLabel(this);
  cameras_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Long specs are cut, not allowed to widen the window (the whole is in the tooltip).
  cameras_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  record_ = new QToolButton(this);
  record_->setObjectName(QStringLiteral("record_button"));
  record_->setFocusPolicy(Qt::NoFocus);  // Space and arrows belong to the window shortcuts
  record_->setAutoRaise(true);
  record_->setIconSize(QSize(24, 24));
  record_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  record_->setPopupMode(QToolButton::MenuButtonPopup);
  auto* menu = new QMenu(record_);
  menu->addAction(tr("Record into folder…"), this, &LiveBar::ChooseParent);
  record_->setMenu(menu);
  connect(record_, &QToolButton::clicked, this, [this] {
    if (recording_now_) {
      emit StopRequested();
    } else {
      emit RecordRequested(DefaultRecordingsParent());
    }
  });
  recording_ = new QLabel(this);
  recording_->setObjectName(QStringLiteral("recording_label"));
  layout->addWidget(live);
  layout->addWidget(cameras_, 1);
  layout->addWidget(recording_);
  layout->addWidget(record_);
  ShowRecording(nullptr);
}

void LiveBar::SetConnection(const LiveConnection& connection) {
  cameras_->setText(tr("%1  |  %2").arg(connection.left, connection.right));
  cameras_->setToolTip(
      tr("left: %1\nright: %2\nrig: %3")
          .arg(connection.left, connection.right, QDir::toNativeSeparators(connection.rig_path)));
}

void LiveBar::ShowRecording(const RecorderStatus* status) {
  // Polled a few times a second: widgets change only when what they show does, so the window
  // repaints no more than it must.
  const bool recording = status != nullptr;
  if (recording != recording_now_ || record_->text().isEmpty()) {
    recording_now_ = recording;
    record_->setText(recording ? tr("Stop") : tr("Record"));
    record_->setToolTip(recording ? tr("Stop recording")
                                  : tr("Record both cameras into a new folder of %1")
                                        .arg(QDir::toNativeSeparators(DefaultRecordingsParent())));
    UpdateIcon();
  }
  QString text, dir;
  if (status) {
    dir = QString::fromStdString(status->dir);
    text =
        tr("● REC %1 · %2 frames").arg(FormatTime(status->elapsed_s)).arg(status->frames_written);
    if (status->frames_dropped > 0) text += tr(" (%1 dropped)").arg(status->frames_dropped);
    text += tr(" · %1 free · %2").arg(FormatBytes(status->free_bytes), QDir(dir).dirName());
  }
  if (text == recording_->text()) return;
  recording_->setText(text);
  recording_->setToolTip(QDir::toNativeSeparators(dir));
}

QString LiveBar::recording_text() const { return recording_->text(); }

void LiveBar::ChooseParent() {
  const QString parent = QFileDialog::getExistingDirectory(
      this, tr("Folder for recordings (each goes into a new folder named by its start)"),
      DefaultRecordingsParent());
  if (parent.isEmpty()) return;
  QSettings().setValue(settings::kRecordingsParent, parent);
  if (!recording_now_) emit RecordRequested(parent);
}

void LiveBar::UpdateIcon() {
  const QColor color = recording_now_ ? palette().color(QPalette::ButtonText)
                                      : ColorsFor(CurrentPalette()).target_lost;
  record_->setIcon(MediaIcon(recording_now_ ? MediaGlyph::kStop : MediaGlyph::kRecord, color));
}

void LiveBar::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange && record_) UpdateIcon();
}

}  // namespace lookout::gui
