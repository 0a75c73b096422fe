#include "gui/overlay_geometry.h"

#include "core/image/rectification.h"

#include <cmath>

namespace lookout::gui {
namespace {

QPointF ToOriginal(const StereoRectification* rectification, Side side, double u, double v) {
  if (!rectification) return {u, v};
  const Eigen::Vector2d px = rectification->ToOriginal(side, Eigen::Vector2d(u, v));
  return {px.x(), px.y()};
}

}  // namespace

OverlayGeometry MakeOverlayGeometry(const FrameResult& result,
                                    const StereoRectification* rectification) {
  OverlayGeometry overlay;
  for (const SalientPoint& point : result.salient) {
    const QPointF px = ToOriginal(rectification, Side::kLeft, point.u, point.v);
    (point.polarity > 0 ? overlay.salient_rising : overlay.salient_falling).push_back(px);
  }
  overlay.match_left.reserve(result.points.size());
  overlay.match_right.reserve(result.points.size());
  for (const MeasuredPoint& point : result.points) {
    overlay.match_left.emplace_back(point.left_px.x(), point.left_px.y());
    overlay.match_right.push_back(ToOriginal(
        rectification, Side::kRight, point.match.u - point.match.disparity_px, point.match.v));
  }
  for (int c = 0; c < 2; ++c) {
    const SeaSkyLine& line = result.motion.lines[c];
    for (const HullPointFix& fix : result.motion.cameras[c].points) {
      if (fix.found) overlay.hull_marks[c].emplace_back(fix.pixel.x(), fix.pixel.y());
    }
    if (!line.found || !rectification) continue;
    // v = vH - tan θH (u - u0) across the image (see SeaSkyLine).
    const Intrinsics& k = rectification->camera_intrinsics(static_cast<Side>(c));
    const double slope = -std::tan(line.theta_deg * M_PI / 180.0);
    const double u1 = k.width_px - 1.0;
    overlay.horizon[c] =
        QLineF(0.0, line.v_px + slope * (0.0 - k.u0), u1, line.v_px + slope * (u1 - k.u0));
  }
  return overlay;
}

}  // namespace lookout::gui
