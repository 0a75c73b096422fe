#include "gui/live_status_readout.h"

#include "gui/display_colors.h"

#include <cmath>

#include <QLabel>
#include <QStatusBar>

namespace lookout::gui {
namespace {

// What of a lost camera's error fits the status bar beside the other figures.
constexpr int kStatusErrorChars = 48;

bool AnyLost(const LiveStatus& status) {
  return status.cameras[0].state == CameraState::kLost ||
         status.cameras[1].state == CameraState::kLost;
}

}  // namespace

QString DescribeCamera(const CameraStatus& camera, const WallClock& wall, int max_error_chars) {
  const QString name = QString::fromStdString(camera.name);
  const QString letter = name.left(1).toUpper();
  switch (camera.state) {
    case CameraState::kStreaming: {
      QString text = QObject::tr("%1 %2 fps").arg(letter).arg(camera.fps, 0, 'f', 1);
      if (camera.reconnects > 0) text += QObject::tr(" (%1 reconnects)").arg(camera.reconnects);
      return text;
    }
    case CameraState::kConnecting:
      return QObject::tr("%1 connecting…").arg(letter);
    case CameraState::kStopped:
      return QObject::tr("%1 stopped").arg(letter);
    case CameraState::kLost:
      break;
  }
  QString error = QString::fromStdString(camera.error);
  if (max_error_chars >= 0 && error.size() > max_error_chars) {
    error = error.left(max_error_chars).trimmed() + QStringLiteral("…");
  }
  // The retry before the error: the status bar cuts what does not fit at the end.
  return QObject::tr("%1 LOST since %2, retry in %3 s: %4")
      .arg(name.toUpper(), wall(camera.since_s).toString(QStringLiteral("HH:mm:ss")))
      .arg(std::ceil(camera.retry_in_s), 0, 'f', 0)
      .arg(error);
}

QString LostCameraNote(const CameraStatus& camera, const WallClock& wall) {
  if (camera.state != CameraState::kLost) return {};
  QString note = QObject::tr("since %1 — %2\nnext attempt in %3 s")
                     .arg(wall(camera.since_s).toString(QStringLiteral("HH:mm:ss")),
                          QString::fromStdString(camera.error))
                     .arg(std::ceil(camera.retry_in_s), 0, 'f', 0);
  if (camera.reconnects > 0) note += QObject::tr(" (%1 reconnects so far)").arg(camera.reconnects);
  return note;
}

QString DescribeLiveStatus(const LiveStatus& status, const WallClock& wall, int max_error_chars) {
  QStringList parts;
  for (const CameraStatus& camera : status.cameras) {
    parts << DescribeCamera(camera, wall, max_error_chars);
  }
  const PairingStats& pairing = status.pairing;
  if (pairing.pairs > 0) {
    parts << QObject::tr("offset %1 ± %2 ms")
                 .arg(pairing.offset_s * 1000.0, 0, 'f', 1)
                 .arg(pairing.offset_spread_s * 1000.0, 0, 'f', 1);
  }
  parts << QObject::tr("unpaired %1/%2").arg(pairing.unpaired[0]).arg(pairing.unpaired[1]);
  if (status.single_frames > 0) parts << QObject::tr("single %1").arg(status.single_frames);
  if (status.dropped > 0) parts << QObject::tr("source dropped %1").arg(status.dropped);
  return parts.join(QStringLiteral(" · "));
}

LiveStatusReadout::LiveStatusReadout(QStatusBar* bar) : QObject(bar), label_(new QLabel(bar)) {
  label_->setObjectName(QStringLiteral("live_status"));
  label_->setContentsMargins(6, 0, 6, 0);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // First among the permanent figures: the cameras are what matters most while live.
  bar->insertPermanentWidget(0, label_);
  label_->hide();
}

void LiveStatusReadout::Show(const LiveStatus& status, const WallClock& wall) {
  text_ = DescribeLiveStatus(status, wall);
  const QString shown = DescribeLiveStatus(status, wall, kStatusErrorChars);
  const QColor color = AnyLost(status)
                           ? ColorsFor(CurrentPalette()).target_lost
                           : label_->parentWidget()->palette().color(QPalette::WindowText);
  label_->show();
  // Polled a few times a second: the label changes only when what it says does, so the window
  // repaints no more than it must.
  if (shown == label_->text() && color == label_->palette().color(QPalette::WindowText)) return;
  label_->setText(shown);
  label_->setToolTip(text_);
  QPalette p = label_->palette();
  p.setColor(QPalette::WindowText, color);
  label_->setPalette(p);
}

void LiveStatusReadout::Clear() {
  text_.clear();
  label_->clear();
  label_->hide();
}

QString LiveStatusReadout::text() const { return text_; }

}  // namespace lookout::gui
