#pragma once

#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace lookout::gui {

// Measures how late the GUI thread's event loop runs a timer that should fire every
// `interval_ms`: the time the GUI was blocked (issue: never more than 20 ms). Samples are
// kept until Reset().
class EventLoopProbe : public QObject {
  Q_OBJECT

 public:
  explicit EventLoopProbe(int interval_ms = 10, QObject* parent = nullptr);

  void Start();
  void Stop();
  void Reset();

  size_t samples() const { return lateness_ms_.size(); }
  // Of the samples from number `first` on (0: all).
  double MaxMs(size_t first = 0) const;
  // The `q`-quantile (0..1) of the lateness, of the samples from number `first` on.
  double QuantileMs(double q, size_t first = 0) const;
  int interval_ms() const { return interval_ms_; }

 private:
  void OnTimeout();

  int interval_ms_;
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ns_ = -1;
  std::vector<double> lateness_ms_;
};

}  // namespace lookout::gui
