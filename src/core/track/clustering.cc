#include "core/track/clustering.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/track/tracker.h"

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

struct Accumulator {
  FrameCluster out;
  double sum_u = 0, sum_v = 0, sum_d = 0, sum_img_u = 0, sum_img_v = 0;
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
    sum_u += l.u;
    sum_v += l.v;
    sum_d += l.disparity_px;
    sum_img_u += p.left_px.x();
    sum_img_v += p.left_px.y();
    sum_world += p.world_m;
    c.u_min_px = std::min(c.u_min_px, p.left_px.x());
    c.u_max_px = std::max(c.u_max_px, p.left_px.x());
    c.v_min_px = std::min(c.v_min_px, p.left_px.y());
    c.v_max_px = std::max(c.v_max_px, p.left_px.y());
    out.u_min = std::min(out.u_min, l.u);
    out.u_max = std::max(out.u_max, l.u);
    const double n = c.points;
    out.levelled = {sum_u / n, sum_v / n, sum_d / n};
    c.u_px = sum_img_u / n;
    c.v_px = sum_img_v / n;
    c.disparity_px = sum_d / n;
    c.world_m = sum_world / n;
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
