#pragma once

#include "core/nav/ais_targets.h"
#include "core/nav/nav_decoder.h"
#include "core/nav/own_ship_state.h"
#include "core/pipeline/own_ship_input.h"

#include <mutex>

namespace lookout {

// Heading, rate of turn, COG/SOG, position and the velocity over ground from `state` at the
// capture time `t`, each when valid (not stale), added to `input` (whose attitude it leaves).
void AddNavigation(const OwnShipState& state, double t, OwnShipInput* input);

// The live navigation picture, shared between the threads of the navigation inputs (a gpsd, a
// UDP port, a serial line: bridge's NavInput), which add what they decode, and the pipeline's
// thread, which asks for own ship and AIS at each frame's capture time. Receive times and capture
// times are both on the steady clock. Thread-safe; every call holds a short lock.
class NavFeed {
 public:
  explicit NavFeed(const OwnShipOptions& options = {}) : state_(options) {}

  // A line one input decoded, received at `receive_time_s`.
  void Add(const NavLine& line, double receive_time_s);
  // Own ship and the AIS stations (OwnShipInput::ais_targets) at `t` from what has arrived.
  void AddNavigation(double t, OwnShipInput* input) const;
  // When the last own-ship sentence arrived; -1 before any.
  double last_received_s() const;

 private:
  mutable std::mutex mutex_;
  OwnShipState state_;
  AisTargetTable ais_;
  double last_received_s_ = -1.0;
};

}  // namespace lookout
