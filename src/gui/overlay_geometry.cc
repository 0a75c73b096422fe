#include "gui/overlay_geometry.h"

#include "core/image/rectification.h"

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
  // overlay.horizon_left stays empty until FrameResult carries the sea-sky line (issue 5).
  return overlay;
}

}  // namespace lookout::gui
