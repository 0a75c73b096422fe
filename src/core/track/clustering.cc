#include "core/track/clustering.h"

#include "core/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout {

LevelledPoint Level(const MeasuredPoint& point, double focal_px) {
  const Eigen::Vector3d& w = point.world_m;
  const double horizontal = std::hypot(w.x(), w.z());
  return {focal_px * std::atan2(w.x(), w.z()), -focal_px * std::atan2(w.y(), horizontal),
          point.match.disparity_px};
}

double DisparityTolerance(double disparity_px, double absolute_px, double share) {
  return std::max(absolute_px, share * std::abs(disparity_px));
}

namespace {

// A point's weight in its cluster's mean: inverse variance. Glare-cost matches (a hull against
// sun glitter) are about four times less precise in disparity than plain SSD ones
// (measurement_accuracy: 0.25 px RMS against 0.03-0.07 px), so they count a sixteenth: a ship
// that plain matches see keeps their precision, a boat seen only against the glitter is still
// placed.
double MeanWeight(const MeasuredPoint& p) { return p.match.glare ? 1.0 / 16.0 : 1.0; }

struct Accumulator {
  FrameCluster out;
  double sum_w = 0, sum_u = 0, sum_v = 0, sum_d = 0, sum_img_u = 0, sum_img_v = 0;
  Eigen::Vector3d sum_world = Eigen::Vector3d::Zero();

  void Add(const MeasuredPoint& p, const LevelledPoint& l) {
    Cluster& c = out.cluster;
    if (c.points == 0) {
      c.polarity = p.match.polarity;
      c.u_min_px = c.u_max_px = p.left_px.x();
      c.v_min_px = c.v_max_px = p.left_px.y();
      out.u_min = out.u_max = l.u;
    }
    ++c.points;
    const double w = MeanWeight(p);
    sum_w += w;
    sum_u += w * l.u;
    sum_v += w * l.v;
    sum_d += w * l.disparity_px;
    sum_img_u += w * p.left_px.x();
    sum_img_v += w * p.left_px.y();
    sum_world += w * p.world_m;
    c.u_min_px = std::min(c.u_min_px, p.left_px.x());
    c.u_max_px = std::max(c.u_max_px, p.left_px.x());
    c.v_min_px = std::min(c.v_min_px, p.left_px.y());
    c.v_max_px = std::max(c.v_max_px, p.left_px.y());
    out.u_min = std::min(out.u_min, l.u);
    out.u_max = std::max(out.u_max, l.u);
    out.levelled = {sum_u / sum_w, sum_v / sum_w, sum_d / sum_w};
    c.u_px = sum_img_u / sum_w;
    c.v_px = sum_img_v / sum_w;
    c.disparity_px = sum_d / sum_w;
    c.world_m = sum_world / sum_w;
  }
};

}  // namespace

std::vector<FrameCluster> ClusterPoints(const std::vector<MeasuredPoint>& points, double focal_px,
                                        const ClusterOptions& options) {
  std::vector<Accumulator> clusters;
  for (const MeasuredPoint& p : points) {
    const LevelledPoint l = Level(p, focal_px);
    Accumulator* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (Accumulator& c : clusters) {
      if (options.split_polarity && c.out.cluster.polarity != p.match.polarity) continue;
      const LevelledPoint& m = c.out.levelled;
      const double du = std::abs(l.u - m.u) / options.max_du_px;
      const double dv = std::abs(l.v - m.v) / options.max_dv_px;
      const double dd = std::abs(l.disparity_px - m.disparity_px) /
                        DisparityTolerance(m.disparity_px, options.max_dd_px, options.max_dd_share);
      if (du > 1.0 || dv > 1.0 || dd > 1.0) continue;
      const double distance = du * du + dv * dv + dd * dd;
      if (distance < best_distance) {
        best_distance = distance;
        best = &c;
      }
    }
    if (best == nullptr) {
      clusters.emplace_back();
      best = &clusters.back();
    }
    best->Add(p, l);
  }
  std::vector<FrameCluster> result;
  for (const Accumulator& c : clusters) {
    if (c.out.cluster.points >= options.min_points) result.push_back(c.out);
  }
  return result;
}

}  // namespace lookout
