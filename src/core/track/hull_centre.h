#pragma once

#include <optional>

#include <Eigen/Core>

namespace lookout {

// Where a target's hull centre lies from its reference point (issue 20 item 2). The tracker's
// filter follows a point fixed on the hull, wherever the ship was first seen (often its
// superstructure, near one end), so that course and speed do not drift as parts of the hull
// come and go; the officer, TLL, CPA and AIS fusion want the centre. Two things tell where it
// is: the grouped extent's centre across the line of sight, every frame, and, once the course
// is known and the ship is not end-on, the reference point's place along the hull, which is
// fixed on the ship and so is learnt once and held (also when it turns end-on).
class HullCentre {
 public:
  // This frame's extent: its centre `across_m` from the reference point, across the line of
  // sight (positive to the right, bearing increasing).
  void MeasureAcross(double across_m);
  // With the hull's direction known (`heading_unit`, world frame: the course over ground while
  // the vector is valid), the reference point's place along it, from the across offset; not
  // learnt within 30 deg of end-on, where the across extent says little.
  void LearnAlongHull(const Eigen::Vector2d& reference_xz, const Eigen::Vector2d& heading_unit);
  // The offset from the reference point at `reference_xz` to the centre in the world frame:
  // across the line of sight from the extent, and along it from the place on the hull once
  // that is learnt and the direction known; zero before any extent.
  Eigen::Vector2d Offset(const Eigen::Vector2d& reference_xz,
                         const std::optional<Eigen::Vector2d>& heading_unit) const;
  std::optional<double> along_hull_m() const { return along_hull_m_; }

 private:
  std::optional<double> across_m_;      // smoothed
  std::optional<double> along_hull_m_;  // from the reference point to the centre, smoothed
  // How much of the along-hull offset's part along the line of sight is applied: it comes in
  // over a few seconds, so the position does not jump when the course becomes known.
  double along_weight_ = 0.0;
};

}  // namespace lookout
