#include "core/pipeline/nav_feed.h"

#include "core/geometry/rotation.h"
#include "core/util/units.h"

#include <cmath>

namespace lookout {

void AddNavigation(const OwnShipState& state, double t, OwnShipInput* input) {
  OwnShipInput& out = *input;
  const OwnShipSnapshot snapshot = state.At(t);
  if (snapshot.heading_deg.valid()) {
    out.heading_deg = *snapshot.heading_deg.value;
    out.heading_source = snapshot.heading_deg.source;
  }
  if (snapshot.rot_deg_per_min.valid()) out.rot_deg_per_min = *snapshot.rot_deg_per_min.value;
  if (snapshot.cog_deg.valid()) out.cog_deg = *snapshot.cog_deg.value;
  if (snapshot.sog_kn.valid()) out.sog_kn = *snapshot.sog_kn.value;
  if (snapshot.position.valid()) out.position = *snapshot.position.value;
  if (snapshot.utc_s.valid()) out.utc_s = *snapshot.utc_s.value;
  if (out.sog_kn) {
    // Along the course over ground relative to the heading; without both, along the heading.
    // COG comes once a second and is held in between, while the heading turns on with the
    // rate of turn: the angle between them (drift, leeway, yaw) is taken at COG's own time,
    // or on a turn at 3 deg/s the velocity would point up to 3 deg off.
    double relative_deg = 0.0;
    if (out.cog_deg && out.heading_deg) {
      const NavValue<double> then = state.At(t - snapshot.cog_deg.age_s).heading_deg;
      relative_deg = *out.cog_deg - (then.valid() ? *then.value : *out.heading_deg);
    }
    const double a = DegToRad(relative_deg);
    out.velocity_mps = *out.sog_kn * kKnotMps * Eigen::Vector2d(std::sin(a), std::cos(a));
  }
}

void NavFeed::Add(const NavLine& line, double receive_time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (line.ais) ais_.Add(*line.ais, receive_time_s);
  if (!line.sentence.ok()) return;
  state_.Add(line.sentence, receive_time_s);
  last_received_s_ = receive_time_s;
}

void NavFeed::AddNavigation(double t, OwnShipInput* input) const {
  std::lock_guard<std::mutex> lock(mutex_);
  lookout::AddNavigation(state_, t, input);
  input->ais_targets = ais_.At(t);
}

double NavFeed::last_received_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_received_s_;
}

}  // namespace lookout
