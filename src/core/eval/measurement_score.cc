#include "core/eval/measurement_score.h"

#include "core/sim/truth_probe.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace lookout {

std::vector<PointTruth> ScorePoints(const SceneModel& scene, const StereoRectification& rect,
                                    const FrameResult& result, int frame, double window_radius_px) {
  const double t = scene.CaptureTime(Side::kLeft, frame);
  const Camera left = scene.CameraAt(Side::kLeft, frame, t);
  const Eigen::Matrix3d ship_from_world = WorldFromShip(scene.AttitudeAt(t)).transpose();
  const std::vector<PlacedVessel> placed = scene.PlaceVessels(t, left.center_world());
  std::vector<PointTruth> truths;
  truths.reserve(result.points.size());
  for (const MeasuredPoint& p : result.points) {
    PointTruth truth;
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (const ProbeHit& hit : ProbeWindow(scene, placed, left, p.left_px, window_radius_px)) {
      // The true point in the rectified frame: disparity f B / Z.
      const Eigen::Vector3d in_rect = rect.ship_from_rect().transpose() *
                                      (ship_from_world * hit.world_m - rect.center_ship_m());
      const double disparity = rect.focal_px() * rect.baseline_m() / in_rect.z();
      lowest = std::min(lowest, disparity);
      highest = std::max(highest, disparity);
      const double error = std::abs(disparity - p.match.disparity_px);
      if (truth.on_target && error >= std::abs(truth.disparity_px - p.match.disparity_px)) continue;
      truth.on_target = true;
      truth.vessel = hit.vessel;
      truth.disparity_px = disparity;
      truth.range_m = std::hypot(hit.world_m.x(), hit.world_m.z());
    }
    truth.depth_span_px = truth.on_target ? highest - lowest : 0.0;
    truths.push_back(truth);
  }
  return truths;
}

}  // namespace lookout
