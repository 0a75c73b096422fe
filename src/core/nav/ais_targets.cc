#include "core/nav/ais_targets.h"

#include "core/nav/geodesy.h"
#include "core/util/check.h"
#include "core/util/units.h"

#include <cmath>
#include <sstream>

namespace lookout {
namespace {

constexpr uint32_t kMaxMmsi = 999999999;  // nine digits (ITU-R M.585)

bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// The first bad field of a position report, empty when all are usable. The decoder already
// turns "not available" codes into empty fields; this guards the table against anything else
// handing it values (a NaN, latitude 95) that would poison dead reckoning and geodesy.
std::string BadField(const AisPositionReport& r) {
  std::ostringstream why;
  if (r.position && !InRange(r.position->lat_deg, -90.0, 90.0)) {
    why << "latitude " << r.position->lat_deg << " outside -90..90";
  } else if (r.position && !InRange(r.position->lon_deg, -180.0, 180.0)) {
    why << "longitude " << r.position->lon_deg << " outside -180..180";
  } else if (r.sog_kn && !InRange(*r.sog_kn, 0.0, 102.2)) {
    why << "SOG " << *r.sog_kn << " kn outside 0..102.2";
  } else if (r.cog_deg && !InRange(*r.cog_deg, 0.0, 360.0)) {
    why << "COG " << *r.cog_deg << " outside 0..360";
  } else if (r.heading_deg && !InRange(*r.heading_deg, 0.0, 360.0)) {
    why << "heading " << *r.heading_deg << " outside 0..360";
  } else if (r.rot_deg_per_min && !std::isfinite(*r.rot_deg_per_min)) {
    why << "rate of turn is not a number";
  }
  return why.str();
}

}  // namespace

void AisTargetOptions::Check() const {
  LOOKOUT_CHECK(InRange(remove_lost_after_s, 0.0, 3600.0))
      << "ais.remove_lost_after_s: " << remove_lost_after_s << " is outside 0..3600 s";
}

double AisLostAfterS(bool class_b, std::optional<double> sog_kn, std::optional<int> nav_status) {
  if (class_b) return sog_kn && *sog_kn <= 2.0 ? 1080.0 : 180.0;
  const bool moored = nav_status && (*nav_status == 1 || *nav_status == 5);
  if (moored && sog_kn && *sog_kn <= 3.0) return 1080.0;
  if (!sog_kn || *sog_kn <= 14.0) return 60.0;
  return *sog_kn <= 23.0 ? 36.0 : 30.0;
}

AisTargetTable::AisTargetTable(const AisTargetOptions& options) : options_(options) {
  options_.Check();
}

bool AisTargetTable::Reject(uint32_t mmsi, const std::string& why) {
  ++status_.rejected;
  std::ostringstream text;
  text << "AIS MMSI " << mmsi << ": " << why << "; message ignored";
  status_.last_rejection = text.str();
  return false;
}

bool AisTargetTable::Add(const AisMessage& message, double receive_time_s) {
  if (message.own_ship) {
    // Own ship's AIS transponder: its MMSI is ours, and a second receiver's !AIVDM of it too.
    ++status_.own_ship;
    own_mmsi_ = message.mmsi;
    stations_.erase(message.mmsi);
    return false;
  }
  if (own_mmsi_ && message.mmsi == *own_mmsi_) {
    ++status_.own_ship;
    return false;
  }
  if (message.mmsi == 0 || message.mmsi > kMaxMmsi) return Reject(message.mmsi, "invalid MMSI");
  if (!std::isfinite(receive_time_s)) return Reject(message.mmsi, "receive time not a number");
  // Stations silent far beyond their lost time go; the table stays as small as the picture.
  for (auto it = stations_.begin(); it != stations_.end();) {
    const AisTarget& t = it->second.target;
    const bool gone =
        receive_time_s - t.report_time_s > t.lost_after_s + options_.remove_lost_after_s;
    it = gone && it->second.has_position ? stations_.erase(it) : std::next(it);
  }
  bool changed = false;
  if (message.position) changed |= AddPosition(message.mmsi, *message.position, receive_time_s);
  if (message.static_data) changed |= AddStatic(message.mmsi, message.type, *message.static_data);
  return changed;
}

bool AisTargetTable::AddPosition(uint32_t mmsi, const AisPositionReport& report, double time_s) {
  const std::string bad = BadField(report);
  if (!bad.empty()) return Reject(mmsi, bad);
  if (!report.position) {
    ++status_.no_position;
    return false;
  }
  Station& s = stations_[mmsi];
  AisTarget& t = s.target;
  t.mmsi = mmsi;
  t.class_b = report.class_b;
  t.nav_status = report.nav_status;
  t.reported_position = t.position = *report.position;
  t.report_time_s = time_s;
  t.sog_kn = report.sog_kn;
  t.cog_deg = report.cog_deg;
  t.heading_deg = report.heading_deg;
  t.rot_deg_per_min = report.rot_deg_per_min;
  t.lost_after_s = AisLostAfterS(t.class_b, t.sog_kn, t.nav_status);
  s.has_position = true;
  ++status_.position_reports;
  return true;
}

bool AisTargetTable::AddStatic(uint32_t mmsi, int type, const AisStaticData& data) {
  if (data.dimensions) {
    const AisDimensions& d = *data.dimensions;
    if (d.to_bow_m < 0 || d.to_stern_m < 0 || d.to_port_m < 0 || d.to_starboard_m < 0)
      return Reject(mmsi, "negative dimension");
  }
  if (data.draught_m && !std::isfinite(*data.draught_m)) return Reject(mmsi, "draught NaN");
  Station& s = stations_[mmsi];
  AisTarget& t = s.target;
  t.mmsi = mmsi;
  // Message 24 is class B's; 5 class A's. (19 carries its class in the position part.)
  if (type == 24) t.class_b = true;
  if (type == 5) t.class_b = false;
  if (data.name) t.name = *data.name;
  if (data.callsign) t.callsign = *data.callsign;
  if (data.ship_type) t.ship_type = data.ship_type;
  if (data.dimensions) t.dimensions = data.dimensions;
  ++status_.static_reports;
  return true;
}

std::vector<AisTarget> AisTargetTable::At(double time_s) const {
  std::vector<AisTarget> out;
  for (const auto& [mmsi, s] : stations_) {
    if (!s.has_position) continue;
    AisTarget t = s.target;
    t.age_s = time_s - t.report_time_s;
    if (t.age_s > t.lost_after_s + options_.remove_lost_after_s) continue;
    t.lost = t.age_s > t.lost_after_s;
    if (t.sog_kn && t.cog_deg && *t.sog_kn > 0.0 && t.age_s != 0.0) {
      // Backwards too (a frame captured before the report's reception): along the reverse.
      const double run_m = *t.sog_kn * kKnotMps * t.age_s;
      t.position = PositionAt(t.reported_position, std::abs(run_m),
                              run_m >= 0.0 ? *t.cog_deg : *t.cog_deg + 180.0);
    }
    out.push_back(std::move(t));
  }
  return out;
}

void AisTargetTable::Reset() {
  stations_.clear();
  own_mmsi_.reset();
  status_ = {};
}

}  // namespace lookout
