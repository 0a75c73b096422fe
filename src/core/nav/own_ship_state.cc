#include "core/nav/own_ship_state.h"

#include "core/nav/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout {
namespace {

// 6.4 s of a 10 Hz gyro: frames are processed well within that of their capture.
constexpr size_t kMaxSamples = 64;
// UTC is carried on by the steady clock, which keeps it within milliseconds for minutes.
constexpr double kUtcStaleS = 60.0;
constexpr double kPi = 3.14159265358979323846;
// No rate of turn to extrapolate with: the value is held.
constexpr double kNoRate = std::numeric_limits<double>::quiet_NaN();

template <typename V>
using Sample = OwnShipState::Sample<V>;
template <typename V>
using History = OwnShipState::History<V>;

template <typename V>
void Insert(History<V>* history, double time_s, const V& value, const std::string& source) {
  // Inputs on different threads may hand samples over slightly out of order.
  const auto at = std::upper_bound(history->begin(), history->end(), time_s,
                                   [](double t, const Sample<V>& s) { return t < s.time_s; });
  history->insert(at, Sample<V>{time_s, value, source});
  while (history->size() > kMaxSamples) history->pop_front();
}

// The samples around a time: the last at or before it (and the one before that), the first
// after it.
template <typename V>
struct Around {
  const Sample<V>* previous = nullptr;
  const Sample<V>* before = nullptr;
  const Sample<V>* after = nullptr;
  double fraction = 0.0;  // of the way from `before` to `after`
};

template <typename V>
Around<V> Find(const History<V>& history, double time_s) {
  Around<V> a;
  const auto it = std::upper_bound(history.begin(), history.end(), time_s,
                                   [](double t, const Sample<V>& s) { return t < s.time_s; });
  if (it != history.end()) a.after = &*it;
  if (it != history.begin()) {
    a.before = &*(it - 1);
    if (it - 1 != history.begin()) a.previous = &*(it - 2);
  }
  if (a.before && a.after) {
    a.fraction = (time_s - a.before->time_s) / (a.after->time_s - a.before->time_s);
  }
  return a;
}

// Source, age and staleness from the nearest sample; the value is left to the caller.
template <typename T, typename V>
NavValue<T> Describe(const Around<V>& a, double time_s, double stale_s) {
  NavValue<T> out;
  const Sample<V>* nearest = a.before;
  if (!nearest || (a.after && a.after->time_s - time_s < time_s - nearest->time_s)) {
    nearest = a.after;
  }
  if (!nearest) return out;
  out.source = nearest->source;
  out.age_s = std::abs(time_s - nearest->time_s);
  out.stale = out.age_s > stale_s;
  return out;
}

NavValue<double> ScalarAt(const History<double>& history, double time_s, double stale_s) {
  const Around<double> a = Find(history, time_s);
  NavValue<double> out = Describe<double>(a, time_s, stale_s);
  if (a.before && a.after) {
    out.value = a.before->value + (a.after->value - a.before->value) * a.fraction;
  } else if (a.before || a.after) {
    out.value = (a.before ? a.before : a.after)->value;
  }
  return out;
}

// Angles interpolate the short way round; after the last sample they turn on at `rate_deg_per_s`
// (NaN: held), for at most `stale_s`.
NavValue<double> AngleAt(const History<double>& history, double time_s, double stale_s,
                         double rate_deg_per_s) {
  const Around<double> a = Find(history, time_s);
  NavValue<double> out = Describe<double>(a, time_s, stale_s);
  if (a.before && a.after) {
    out.value =
        WrapDeg360(a.before->value + WrapDeg180(a.after->value - a.before->value) * a.fraction);
  } else if (a.before) {
    const double dt_s = std::min(time_s - a.before->time_s, stale_s);
    const double turn_deg = std::isfinite(rate_deg_per_s) ? rate_deg_per_s * dt_s : 0.0;
    out.value = WrapDeg360(a.before->value + turn_deg);
  } else if (a.after) {
    out.value = a.after->value;
  }
  return out;
}

// Dead reckoning on a flat Earth over a few seconds: one minute of latitude is a nautical mile.
LatLon Advance(const LatLon& from, double cog_deg, double sog_kn, double dt_s) {
  const double distance_nm = sog_kn * dt_s / 3600.0;
  const double cog_rad = cog_deg * kPi / 180.0;
  LatLon to;
  to.lat_deg = std::clamp(from.lat_deg + distance_nm * std::cos(cog_rad) / 60.0, -90.0, 90.0);
  const double cos_lat = std::max(std::cos(from.lat_deg * kPi / 180.0), 1e-6);
  to.lon_deg = WrapDeg180(from.lon_deg + distance_nm * std::sin(cog_rad) / (60.0 * cos_lat));
  return to;
}

}  // namespace

const ParameterTable<OwnShipOptions>& OwnShipParameters() {
  using O = OwnShipOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Double("heading_stale_s", "Heading is stale after this long without a sample", "s", 0.1,
                  600, [](O& o) -> double& { return o.heading_stale_s; })
          .Double("position_stale_s", "Position is stale after this long without a sample", "s",
                  0.1, 600, [](O& o) -> double& { return o.position_stale_s; })
          .Double("velocity_stale_s", "COG and SOG are stale after this long without a sample", "s",
                  0.1, 600, [](O& o) -> double& { return o.velocity_stale_s; })
          .Double("rot_stale_s", "Rate of turn is stale after this long without a sample", "s", 0.1,
                  600, [](O& o) -> double& { return o.rot_stale_s; })
          .Double("cog_heading_min_sog_kn", "COG stands in for a missing heading above this SOG",
                  "kn", 0, 50, [](O& o) -> double& { return o.cog_heading_min_sog_kn; });
  return table;
}

void OwnShipOptions::Check() const { CheckParameters(OwnShipParameters(), *this, "own_ship."); }

OwnShipState::OwnShipState(const OwnShipOptions& options) : options_(options) { options_.Check(); }

void OwnShipState::Reset() { *this = OwnShipState(options_); }

void OwnShipState::AddHeading(HeadingKind kind, double time_s, double heading_deg,
                              const std::string& source) {
  Insert(&heading_deg_[static_cast<int>(kind)], time_s, WrapDeg360(heading_deg), source);
}

void OwnShipState::AddVelocity(double time_s, std::optional<double> cog_deg,
                               std::optional<double> sog_kn, const std::string& source) {
  if (cog_deg) Insert(&cog_deg_, time_s, *cog_deg, source);
  if (sog_kn) Insert(&sog_kn_, time_s, *sog_kn, source);
  if (cog_deg && sog_kn && *sog_kn >= options_.cog_heading_min_sog_kn) {
    AddHeading(HeadingKind::kCourse, time_s, *cog_deg, source + " COG");
  }
}

void OwnShipState::Add(const NmeaDecoded& sentence, double receive_time_s) {
  if (sentence.ok()) Add(sentence.data, sentence.source, receive_time_s);
}

void OwnShipState::Add(const NmeaData& data, const std::string& source, double t) {
  auto add_utc = [&](const std::optional<UtcTime>& utc) {
    if (utc) Insert(&utc_s_, t, utc->SecondsOfDay(), source);
  };
  if (const auto* d = std::get_if<RmcData>(&data)) {
    add_utc(d->utc);
    if (!d->valid) return;
    if (d->position) Insert(&position_, t, *d->position, source);
    AddVelocity(t, d->cog_deg, d->sog_kn, source);
    if (d->magnetic_variation_deg) variation_deg_ = d->magnetic_variation_deg;
  } else if (const auto* d = std::get_if<GgaData>(&data)) {
    add_utc(d->utc);
    if (d->valid && d->position) Insert(&position_, t, *d->position, source);
  } else if (const auto* d = std::get_if<GllData>(&data)) {
    add_utc(d->utc);
    if (d->valid && d->position) Insert(&position_, t, *d->position, source);
  } else if (const auto* d = std::get_if<VtgData>(&data)) {
    if (d->valid) AddVelocity(t, d->cog_deg, d->sog_kn, source);
  } else if (const auto* d = std::get_if<HdtData>(&data)) {
    if (d->heading_deg) AddHeading(HeadingKind::kTrue, t, *d->heading_deg, source);
  } else if (const auto* d = std::get_if<ThsData>(&data)) {
    if (d->valid && d->heading_deg) AddHeading(HeadingKind::kTrue, t, *d->heading_deg, source);
  } else if (const auto* d = std::get_if<HdgData>(&data)) {
    // A compass without a variation of its own takes the GNSS receiver's (RMC).
    if (d->heading_deg) {
      AddHeading(HeadingKind::kMagnetic, t, *d->heading_deg, source);
    } else if (d->magnetic_heading_deg && variation_deg_) {
      AddHeading(HeadingKind::kMagnetic, t, *d->magnetic_heading_deg + *variation_deg_, source);
    }
  } else if (const auto* d = std::get_if<RotData>(&data)) {
    if (d->valid && d->rot_deg_per_min) Insert(&rot_deg_per_min_, t, *d->rot_deg_per_min, source);
  } else if (const auto* d = std::get_if<OsdData>(&data)) {
    if (d->heading_valid && d->heading_deg) {
      AddHeading(HeadingKind::kTrue, t, *d->heading_deg, source);
    }
    if (d->over_ground()) AddVelocity(t, d->course_deg, d->speed_kn, source);
  } else if (const auto* d = std::get_if<ZdaData>(&data)) {
    add_utc(d->utc);
  }
}

NavValue<double> OwnShipState::HeadingAt(HeadingKind kind, double time_s,
                                         double rate_deg_per_s) const {
  const History<double>& history = heading_deg_[static_cast<int>(kind)];
  if (!std::isfinite(rate_deg_per_s)) {
    // No rate of turn: the turn between the last two samples, when they are close enough.
    const Around<double> a = Find(history, time_s);
    if (a.before && a.previous && !a.after) {
      const double dt_s = a.before->time_s - a.previous->time_s;
      if (dt_s > 0.0 && dt_s <= options_.heading_stale_s) {
        rate_deg_per_s = WrapDeg180(a.before->value - a.previous->value) / dt_s;
      }
    }
  }
  return AngleAt(history, time_s, options_.heading_stale_s, rate_deg_per_s);
}

OwnShipSnapshot OwnShipState::At(double time_s) const {
  OwnShipSnapshot s;
  s.time_s = time_s;
  s.rot_deg_per_min = ScalarAt(rot_deg_per_min_, time_s, options_.rot_stale_s);
  s.sog_kn = ScalarAt(sog_kn_, time_s, options_.velocity_stale_s);
  s.cog_deg = AngleAt(cog_deg_, time_s, options_.velocity_stale_s, kNoRate);

  const double rate_deg_per_s =
      s.rot_deg_per_min.valid() ? *s.rot_deg_per_min.value / 60.0 : kNoRate;
  // The first fresh heading in priority order; without one, the most recent stale one.
  for (HeadingKind kind : {HeadingKind::kTrue, HeadingKind::kMagnetic, HeadingKind::kCourse}) {
    // A COG heading turns with the course, not with the rate of turn.
    const NavValue<double> h =
        HeadingAt(kind, time_s, kind == HeadingKind::kCourse ? kNoRate : rate_deg_per_s);
    if (!h.value) continue;
    const bool better = !s.heading_kind || (s.heading_deg.stale && !h.stale) ||
                        (s.heading_deg.stale && h.stale && h.age_s < s.heading_deg.age_s);
    if (better) {
      s.heading_deg = h;
      s.heading_kind = kind;
    }
  }

  const Around<LatLon> a = Find(position_, time_s);
  s.position = Describe<LatLon>(a, time_s, options_.position_stale_s);
  if (a.before && a.after) {
    const LatLon& p = a.before->value;
    const LatLon& q = a.after->value;
    s.position.value =
        LatLon{p.lat_deg + (q.lat_deg - p.lat_deg) * a.fraction,
               WrapDeg180(p.lon_deg + WrapDeg180(q.lon_deg - p.lon_deg) * a.fraction)};
  } else if (a.before) {
    s.position.value = a.before->value;
    if (s.cog_deg.valid() && s.sog_kn.valid()) {
      const double dt_s = std::min(time_s - a.before->time_s, options_.position_stale_s);
      s.position.value = Advance(a.before->value, *s.cog_deg.value, *s.sog_kn.value, dt_s);
    }
  } else if (a.after) {
    s.position.value = a.after->value;
  }

  const Around<double> u = Find(utc_s_, time_s);
  s.utc_s = Describe<double>(u, time_s, kUtcStaleS);
  const Sample<double>* nearest = u.before ? u.before : u.after;
  if (u.before && u.after && u.after->time_s - time_s < time_s - u.before->time_s) {
    nearest = u.after;
  }
  if (nearest) {
    s.utc_s.value = std::fmod(nearest->value + (time_s - nearest->time_s) + 86400.0, 86400.0);
  }
  return s;
}

}  // namespace lookout
