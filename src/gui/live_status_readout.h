#pragma once

#include "core/live/live_stereo_source.h"

#include <functional>

#include <QDateTime>
#include <QObject>
#include <QString>

class QLabel;
class QStatusBar;

namespace lookout::gui {

// Wall-clock time of a live-clock time (LiveSession::WallTime).
using WallClock = std::function<QDateTime(double live_s)>;

// One camera for the officer: "L 10.0 fps", "R connecting…", or "RIGHT LOST since 14:03:12,
// retry in 2 s: <why>". The error is cut to `max_error_chars` (-1: whole).
QString DescribeCamera(const CameraStatus& camera, const WallClock& wall, int max_error_chars = -1);
// For a lost camera's pane in the video: since when, why, when it is tried again; empty
// unless `camera` is lost.
QString LostCameraNote(const CameraStatus& camera, const WallClock& wall);
// Both cameras, then the pairing: offset ± spread, unpaired images per side, single frames
// shown while a camera was lost, pairs the source dropped.
QString DescribeLiveStatus(const LiveStatus& status, const WallClock& wall,
                           int max_error_chars = -1);

// The status bar's live figures (issue 8), in a permanent label, so temporary messages do not
// hide a lost camera; a lost camera's error, cut short there, is whole in the tooltip.
class LiveStatusReadout : public QObject {
  Q_OBJECT

 public:
  explicit LiveStatusReadout(QStatusBar* bar);

  void Show(const LiveStatus& status, const WallClock& wall);
  void Clear();
  QString text() const;  // plain, uncut

 private:
  QLabel* label_;
  QString text_;
};

}  // namespace lookout::gui
