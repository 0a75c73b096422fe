#pragma once

#include <chrono>
#include <deque>

#include <QObject>
#include <QString>

class QLabel;
class QStatusBar;

namespace lookout::gui {

struct DisplayFrame;
class EventLoopProbe;

// The status bar's permanent figures: processed frame rate, dropped frames, latency from
// the source to the screen, the pipeline's stage times, own ship's attitude and navigation data
// (heading, COG/SOG, position, with their source), how late the GUI thread runs, the file.
class StatusReadout : public QObject {
  Q_OBJECT

 public:
  StatusReadout(QStatusBar* bar, const EventLoopProbe* probe);

  void SetRecording(const QString& dir, const QString& details);
  // A processed frame arrived (call for each, also those not presented).
  void CountFrame();
  // `frame` is now on screen.
  void ShowFrame(const DisplayFrame& frame);
  void Clear();

  double frames_per_s() const { return frames_per_s_; }
  double latency_ms() const { return latency_ms_; }

 private:
  void UpdateLag();

  const EventLoopProbe* probe_;
  QLabel* rate_;
  QLabel* dropped_;
  QLabel* latency_;
  QLabel* times_;
  QLabel* attitude_;
  QLabel* own_ship_;
  QLabel* lag_;
  QLabel* file_;
  std::deque<std::chrono::steady_clock::time_point> arrivals_;  // the last 2 s
  double frames_per_s_ = 0.0;
  double latency_ms_ = 0.0;
};

}  // namespace lookout::gui
