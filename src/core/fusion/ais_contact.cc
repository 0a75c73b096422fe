#include "core/fusion/ais_contact.h"

#include "core/geometry/rotation.h"
#include "core/nav/angles.h"
#include "core/nav/geodesy.h"
#include "core/track/encounter.h"
#include "core/util/units.h"

#include <cmath>
#include <limits>

namespace lookout {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A unit vector of the world frame along a direction relative to own heading.
Eigen::Vector2d Along(double relative_deg) {
  const double a = DegToRad(relative_deg);
  return Eigen::Vector2d(std::sin(a), std::cos(a));
}

}  // namespace

std::vector<AisContact> PlaceAisContacts(const std::vector<AisTarget>& targets,
                                         const AisOwnShip& own) {
  std::vector<AisContact> out;
  out.reserve(targets.size());
  for (const AisTarget& t : targets) {
    AisContact c;
    c.mmsi = t.mmsi;
    c.name = t.name;
    c.callsign = t.callsign;
    c.class_b = t.class_b;
    c.ship_type = t.ship_type;
    c.length_m = t.dimensions && t.dimensions->length_m() > 0 ? t.dimensions->length_m() : kNan;
    c.beam_m = t.dimensions && t.dimensions->beam_m() > 0 ? t.dimensions->beam_m() : kNan;
    c.position = t.position;
    c.age_s = t.age_s;
    c.lost = t.lost;
    c.course_true_deg = t.cog_deg.value_or(kNan);
    c.speed_kn = t.sog_kn.value_or(kNan);
    c.heading_true_deg = t.heading_deg.value_or(kNan);
    c.xz_m = c.velocity_mps = c.velocity_rel_mps = Eigen::Vector2d::Constant(kNan);
    c.range_m = c.bearing_deg = c.course_deg = kNan;
    c.cpa_m = c.tcpa_s = c.bcr_m = c.bct_s = kNan;
    if (own.position && own.heading_deg) {
      const double heading = *own.heading_deg;
      c.placed = true;
      c.xz_m = WorldFromLatLon(*own.position, heading, t.position);
      // The reference point is the GNSS antenna, A metres from the bow and C from port
      // (ITU-R M.1371 Fig. 42): on a large ship the hull's middle lies 100 m from it.
      const std::optional<double> ship_heading = t.heading_deg ? t.heading_deg : t.cog_deg;
      if (t.dimensions && ship_heading) {
        const AisDimensions& d = *t.dimensions;
        const Eigen::Vector2d ahead = Along(*ship_heading - heading);
        const Eigen::Vector2d starboard(ahead.y(), -ahead.x());
        c.xz_m += 0.5 * (d.to_bow_m - d.to_stern_m) * ahead +
                  0.5 * (d.to_starboard_m - d.to_port_m) * starboard;
      }
      c.range_m = c.xz_m.norm();
      c.bearing_deg = WrapDeg360(RadToDeg(std::atan2(c.xz_m.x(), c.xz_m.y())));
      if (t.sog_kn && t.cog_deg) {
        c.course_deg = WrapDeg360(*t.cog_deg - heading);
        c.velocity_mps = *t.sog_kn * kKnotMps * Along(c.course_deg);
        if (own.velocity_mps) {
          c.velocity_rel_mps = c.velocity_mps - *own.velocity_mps;
          const Encounter e = ComputeEncounter(c.xz_m, c.velocity_rel_mps);
          c.cpa_m = e.cpa_m;
          c.tcpa_s = e.tcpa_s;
          c.bcr_m = e.bcr_m;
          c.bct_s = e.bct_s;
        }
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace lookout
