#include "gui/event_loop_probe.h"

#include <algorithm>
#include <cmath>

namespace lookout::gui {
namespace {

constexpr size_t kMaxSamples = 1 << 20;  // ~3 h at 10 ms

}  // namespace

EventLoopProbe::EventLoopProbe(int interval_ms, QObject* parent)
    : QObject(parent), interval_ms_(interval_ms) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(interval_ms_);
  connect(&timer_, &QTimer::timeout, this, &EventLoopProbe::OnTimeout);
}

void EventLoopProbe::Start() {
  clock_.start();
  last_ns_ = -1;
  timer_.start();
}

void EventLoopProbe::Stop() { timer_.stop(); }

void EventLoopProbe::Reset() {
  lateness_ms_.clear();
  last_ns_ = -1;
}

void EventLoopProbe::OnTimeout() {
  const qint64 now_ns = clock_.nsecsElapsed();
  if (last_ns_ >= 0 && lateness_ms_.size() < kMaxSamples) {
    const double late_ms = static_cast<double>(now_ns - last_ns_) / 1e6 - interval_ms_;
    lateness_ms_.push_back(std::max(0.0, late_ms));
  }
  last_ns_ = now_ns;
}

double EventLoopProbe::MaxMs(size_t first) const {
  if (first >= lateness_ms_.size()) return 0.0;
  return *std::max_element(lateness_ms_.begin() + static_cast<long>(first), lateness_ms_.end());
}

double EventLoopProbe::QuantileMs(double q, size_t first) const {
  if (first >= lateness_ms_.size()) return 0.0;
  std::vector<double> sorted(lateness_ms_.begin() + static_cast<long>(first), lateness_ms_.end());
  const auto k =
      static_cast<size_t>(std::clamp(std::ceil(q * static_cast<double>(sorted.size())) - 1.0, 0.0,
                                     static_cast<double>(sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  return sorted[k];
}

}  // namespace lookout::gui
