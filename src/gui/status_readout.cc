#include "gui/status_readout.h"

#include "gui/display_format.h"
#include "gui/display_frame.h"
#include "gui/event_loop_probe.h"

#include <algorithm>
#include <cmath>

#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>
#include <QTimer>

namespace lookout::gui {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::seconds kRateWindow(2);

}  // namespace

StatusReadout::StatusReadout(QStatusBar* bar, const EventLoopProbe* probe)
    : QObject(bar),
      probe_(probe),
      rate_(new QLabel(bar)),
      dropped_(new QLabel(bar)),
      latency_(new QLabel(bar)),
      times_(new QLabel(bar)),
      attitude_(new QLabel(bar)),
      own_ship_(new QLabel(bar)),
      lag_(new QLabel(bar)),
      file_(new QLabel(bar)) {
  rate_->setToolTip(tr("Frames processed per second"));
  dropped_->setToolTip(tr("Frames the processing could not keep up with (skipped to stay live)"));
  latency_->setToolTip(tr("From a frame leaving the source to its result on screen"));
  times_->setToolTip(
      tr("Pipeline stage times of the frame shown: rectification, "
         "pre-processing, detection, matching, triangulation, tracking; motion: hull points, "
         "sea-sky lines and attitude"));
  attitude_->setToolTip(
      tr("Own ship's roll (+ starboard down) and pitch (+ bow up), and where they came from: "
         "the sea-sky line, held from the last line, level (no line), or given (IMU); "
         "'hull' when the hull points fixed the cameras' rotations"));
  own_ship_->setToolTip(
      tr("Own ship from the navigation data (nav.nmea of a recording, or the navigation inputs): "
         "true heading and its sentence, course and speed over ground, position. A value that is "
         "missing or stale reads —; without speed over ground targets' motion is relative"));
  lag_->setToolTip(
      tr("How late the display's event loop ran (99th percentile / maximum); "
         "it should stay below 20 ms"));
  file_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  for (QLabel* label : {rate_, dropped_, latency_, times_, attitude_, own_ship_, lag_, file_}) {
    label->setContentsMargins(6, 0, 6, 0);
    bar->addPermanentWidget(label);
  }
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &StatusReadout::UpdateLag);
  timer->start(1000);
  Clear();
}

void StatusReadout::SetRecording(const QString& dir, const QString& details) {
  // The folder's name only: the whole path (in the tooltip) would crowd out the figures.
  const QString name = QFileInfo(dir).fileName();
  file_->setText(name.isEmpty() ? QDir::toNativeSeparators(dir) : name);
  file_->setToolTip(details);
}

void StatusReadout::CountFrame() {
  const Clock::time_point now = Clock::now();
  arrivals_.push_back(now);
  while (!arrivals_.empty() && now - arrivals_.front() > kRateWindow) arrivals_.pop_front();
  if (arrivals_.size() >= 2) {
    const double span_s = std::chrono::duration<double>(now - arrivals_.front()).count();
    frames_per_s_ = span_s > 0.0 ? static_cast<double>(arrivals_.size() - 1) / span_s : 0.0;
  }
}

void StatusReadout::ShowFrame(const DisplayFrame& frame) {
  // Labels change only here, with the rest of the window: one repaint per presented frame.
  rate_->setText(tr("%1 fps").arg(frames_per_s_, 0, 'f', 1));
  dropped_->setText(tr("dropped %1").arg(frame.dropped_frames));
  latency_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - frame.read_at).count();
  latency_->setText(tr("latency %1 ms").arg(latency_ms_, 0, 'f', 0));
  if (!frame.result) {
    times_->setText(tr("not processed"));
    return;
  }
  const ShipMotion& motion = frame.result->motion;
  const bool hull = motion.cameras[0].measured || motion.cameras[1].measured;
  attitude_->setText(tr("roll %1° pitch %2° (%3%4)")
                         .arg(motion.attitude.roll_deg, 0, 'f', 1)
                         .arg(motion.attitude.pitch_deg, 0, 'f', 1)
                         .arg(QString::fromLatin1(AttitudeSourceName(motion.source)))
                         .arg(hull ? tr(", hull") : QString()));
  own_ship_->setText(OwnShipText(frame.result->own_ship));
  const StageTimes& t = frame.result->times;
  times_->setText(tr("%1 ms (motion %8 · rect %2 · pre %3 · det %4 · match %5 · tri %6 · track %7)")
                      .arg(t.total_ms, 0, 'f', 0)
                      .arg(t.rectify_ms, 0, 'f', 0)
                      .arg(t.preprocess_ms, 0, 'f', 0)
                      .arg(t.detect_ms, 0, 'f', 0)
                      .arg(t.match_ms, 0, 'f', 0)
                      .arg(t.triangulate_ms, 0, 'f', 0)
                      .arg(t.track_ms, 0, 'f', 0)
                      .arg(t.motion_ms, 0, 'f', 0));
}

void StatusReadout::Clear() {
  arrivals_.clear();
  frames_per_s_ = latency_ms_ = 0.0;
  rate_->setText(tr("– fps"));
  dropped_->setText(tr("dropped 0"));
  latency_->setText(tr("latency – ms"));
  times_->setText(QString());
  attitude_->setText(QString());
  own_ship_->setText(QString());
}

void StatusReadout::UpdateLag() {
  if (!probe_ || probe_->samples() == 0) return;
  // Over the last few seconds, so the figure follows what the officer does now.
  const size_t window = static_cast<size_t>(5000 / std::max(1, probe_->interval_ms()));
  const size_t first = probe_->samples() > window ? probe_->samples() - window : 0;
  lag_->setText(tr("GUI lag %1/%2 ms")
                    .arg(probe_->QuantileMs(0.99, first), 0, 'f', 0)
                    .arg(probe_->MaxMs(first), 0, 'f', 0));
}

}  // namespace lookout::gui
