#include "core/nav/geodesy.h"

#include "core/nav/angles.h"
#include "core/util/check.h"

#include <cmath>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

namespace lookout {
namespace {

constexpr double kPi = 3.14159265358979323846;

void CheckPosition(const LatLon& p, const char* what) {
  LOOKOUT_CHECK(std::isfinite(p.lat_deg) && std::abs(p.lat_deg) <= 90.0 &&
                std::isfinite(p.lon_deg) && std::abs(p.lon_deg) <= 180.0)
      << what << " (" << p.lat_deg << ", " << p.lon_deg << ") is not a position on the globe";
}

}  // namespace

LatLon PositionAt(const LatLon& from, double range_m, double true_bearing_deg) {
  CheckPosition(from, "position");
  LOOKOUT_CHECK(std::isfinite(range_m) && range_m >= 0.0) << "range " << range_m << " m";
  LOOKOUT_CHECK(std::isfinite(true_bearing_deg)) << "bearing " << true_bearing_deg;
  LatLon to;
  GeographicLib::Geodesic::WGS84().Direct(from.lat_deg, from.lon_deg, true_bearing_deg, range_m,
                                          to.lat_deg, to.lon_deg);
  to.lon_deg = WrapDeg180(to.lon_deg);
  return to;
}

RangeBearing RangeBearingTo(const LatLon& from, const LatLon& to) {
  CheckPosition(from, "position");
  CheckPosition(to, "position");
  double s12 = 0.0, azi1 = 0.0, azi2 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, s12,
                                           azi1, azi2);
  return {s12, WrapDeg360(azi1)};
}

Eigen::Vector2d WorldFromLatLon(const LatLon& own, double heading_deg, const LatLon& position) {
  const RangeBearing rb = RangeBearingTo(own, position);
  const double relative_rad = (rb.bearing_deg - heading_deg) * kPi / 180.0;
  return rb.range_m * Eigen::Vector2d(std::sin(relative_rad), std::cos(relative_rad));
}

LatLon LatLonFromWorld(const LatLon& own, double heading_deg, const Eigen::Vector2d& xz_m) {
  LOOKOUT_CHECK(xz_m.allFinite()) << "world position (" << xz_m.x() << ", " << xz_m.y() << ")";
  const double relative_deg = std::atan2(xz_m.x(), xz_m.y()) * 180.0 / kPi;
  return PositionAt(own, xz_m.norm(), WrapDeg360(heading_deg + relative_deg));
}

struct LocalTangentPlane::Impl {
  GeographicLib::LocalCartesian local;
};

LocalTangentPlane::LocalTangentPlane(const LatLon& origin) : origin_(origin) {
  CheckPosition(origin, "tangent plane origin");
  impl_ = std::make_shared<const Impl>(
      Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, 0.0)});
}

Eigen::Vector2d LocalTangentPlane::EastNorthM(const LatLon& position) const {
  CheckPosition(position, "position");
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->local.Forward(position.lat_deg, position.lon_deg, 0.0, x, y, z);
  return {x, y};
}

LatLon LocalTangentPlane::ToLatLon(const Eigen::Vector2d& east_north_m) const {
  LOOKOUT_CHECK(east_north_m.allFinite()) << "tangent plane point is not finite";
  double lat = 0.0, lon = 0.0, h = 0.0;
  impl_->local.Reverse(east_north_m.x(), east_north_m.y(), 0.0, lat, lon, h);
  return {lat, WrapDeg180(lon)};
}

}  // namespace lookout
