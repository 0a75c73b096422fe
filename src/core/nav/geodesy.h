#pragma once

#include "core/nav/nmea_data.h"

#include <memory>

#include <Eigen/Core>

namespace lookout {

// Geodesy on the WGS84 ellipsoid through GeographicLib (Debian's libgeographiclib), which only
// this layer links: where a target lies from own position, and where a charted or AIS position
// lies in own ship's world frame (X to starboard, Z ahead along the heading; docs/ARCHITECTURE.md
// "Frames"). Angles in degrees, true bearings clockwise from north.

// Distance and true bearing (the geodesic's azimuth at `from`) from one position to another.
struct RangeBearing {
  double range_m = 0.0;
  double bearing_deg = 0.0;  // 0..360
};

// The position `range_m` from `from` along the geodesic leaving it at `true_bearing_deg`
// (a target's latitude and longitude from own position, its range and its true bearing).
// Throws lookout::Error for a position off the globe or a range that is not finite and >= 0.
LatLon PositionAt(const LatLon& from, double range_m, double true_bearing_deg);

// Geodesic distance and the true bearing at `from`. Throws lookout::Error for a position off
// the globe.
RangeBearing RangeBearingTo(const LatLon& from, const LatLon& to);

// `position` in the world frame of own ship at `own` heading `heading_deg`: range along the
// relative bearing (bearing - heading), (x, z) = range (sin, cos). Exact in range and bearing.
Eigen::Vector2d WorldFromLatLon(const LatLon& own, double heading_deg, const LatLon& position);

// The inverse: a point of the world frame (a tracked target) as latitude and longitude.
LatLon LatLonFromWorld(const LatLon& own, double heading_deg, const Eigen::Vector2d& xz_m);

// A plane tangent to the ellipsoid at `origin` with x east and y north, in metres
// (GeographicLib::LocalCartesian at height 0): the simulator's ground frame. Within a few
// kilometres of the origin distances agree with the geodesic's to millimetres.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const LatLon& origin);
  const LatLon& origin() const { return origin_; }
  Eigen::Vector2d EastNorthM(const LatLon& position) const;
  LatLon ToLatLon(const Eigen::Vector2d& east_north_m) const;

 private:
  struct Impl;
  LatLon origin_;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace lookout
