#include "core/sim/vessel_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace lookout {
namespace {

Eigen::Vector3f ToFloat(const double* rgb) {
  return Eigen::Vector3f(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                         static_cast<float>(rgb[2]));
}

void AddPlane(ConvexPart* part, const Eigen::Vector3d& normal, const Eigen::Vector3d& through) {
  const Eigen::Vector3d n = normal.normalized();
  part->planes.emplace_back(n.x(), n.y(), n.z(), n.dot(through));
}

// Box from min to max corner.
ConvexPart Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
               const Eigen::Vector3f& albedo) {
  ConvexPart part;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = 1.0;
    AddPlane(&part, n, hi);
    AddPlane(&part, -n, lo);
  }
  part.box_min = lo;
  part.box_max = hi;
  part.albedo = albedo;
  return part;
}

// Hull: a prism with a pointed bow in plan view, from y = -draft to the deck at y = freeboard.
ConvexPart Hull(double length, double beam, double freeboard, double bow_fraction,
                const Eigen::Vector3f& albedo) {
  const double half_l = 0.5 * length, half_b = 0.5 * beam;
  const double draft = std::max(0.5, 0.4 * freeboard);
  ConvexPart part = Box(Eigen::Vector3d(-half_b, -draft, -half_l),
                        Eigen::Vector3d(half_b, freeboard, half_l), albedo);
  const double z_shoulder = half_l - bow_fraction * length;
  const Eigen::Vector3d shoulder(half_b, 0.0, z_shoulder);
  AddPlane(&part, Eigen::Vector3d(half_l - z_shoulder, 0.0, half_b), shoulder);
  AddPlane(&part, Eigen::Vector3d(-(half_l - z_shoulder), 0.0, half_b),
           Eigen::Vector3d(-half_b, 0.0, z_shoulder));
  return part;
}

}  // namespace

VesselModel BuildVesselModel(const TargetSpec& spec) {
  VesselModel model;
  const double l = spec.length_m;
  model.length_m = l;
  const Eigen::Vector3f hull_c = ToFloat(spec.hull_color);
  const Eigen::Vector3f super_c = ToFloat(spec.super_color);
  const Eigen::Vector3f dark(0.08f, 0.08f, 0.09f);
  auto box = [&model](double x0, double y0, double z0, double x1, double y1, double z1,
                      const Eigen::Vector3f& c) {
    model.parts.push_back(Box(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1), c));
  };
  auto point = [&model](const char* name, double x, double y, double z) {
    model.reference_points.push_back({name, Eigen::Vector3d(x, y, z)});
  };
  // Heights: top of the superstructure is spec.height_m when given.
  auto top_or = [&spec](double fallback) { return spec.height_m > 0.0 ? spec.height_m : fallback; };

  switch (spec.type) {
    case VesselType::kBuoy: {
      const double d = l, h = top_or(std::max(2.0, 1.2 * l));
      box(-0.5 * d, -1.0, -0.5 * d, 0.5 * d, 0.6 * h, 0.5 * d, hull_c);
      box(-0.2 * d, 0.6 * h, -0.2 * d, 0.2 * d, h, 0.2 * d, dark);
      point("top", 0, h, 0);
      break;
    }
    case VesselType::kPier: {
      const double w = l, h = top_or(15.0);
      box(-0.5 * w, -2.0, -0.5 * w, 0.5 * w, h, 0.5 * w, hull_c);
      point("top", 0, h, 0);
      break;
    }
    case VesselType::kSpeedboat: {
      const double b = spec.beam_m > 0 ? spec.beam_m : 0.35 * l, f = 0.12 * l;
      model.parts.push_back(Hull(l, b, f, 0.3, hull_c));
      const double h = top_or(f + 0.14 * l);
      box(-0.3 * b, f, -0.15 * l, 0.3 * b, h, 0.05 * l, dark);
      point("bow", 0, f, 0.5 * l);
      point("stern", 0, f, -0.5 * l);
      point("bridge", 0, h, -0.05 * l);
      break;
    }
    case VesselType::kFishing: {
      const double b = spec.beam_m > 0 ? spec.beam_m : 0.3 * l, f = 0.1 * l;
      model.parts.push_back(Hull(l, b, f, 0.25, hull_c));
      const double h = top_or(f + 0.18 * l);
      box(-0.4 * b, f, 0.05 * l, 0.4 * b, h, 0.28 * l, super_c);
      box(-0.04 * b, h, 0.12 * l, 0.04 * b, h + 0.22 * l, 0.16 * l, dark);   // mast
      box(-0.45 * b, f, -0.45 * l, -0.38 * b, f + 0.2 * l, -0.4 * l, dark);  // gantry legs
      box(0.38 * b, f, -0.45 * l, 0.45 * b, f + 0.2 * l, -0.4 * l, dark);
      box(-0.45 * b, f + 0.17 * l, -0.45 * l, 0.45 * b, f + 0.2 * l, -0.4 * l, dark);
      point("bow", 0, f, 0.5 * l);
      point("stern", 0, f, -0.5 * l);
      point("bridge", 0, h, 0.16 * l);
      point("mast_top", 0, h + 0.22 * l, 0.14 * l);
      break;
    }
    case VesselType::kFerry: {
      const double b = spec.beam_m > 0 ? spec.beam_m : l / 5.5;
      const double f = std::min(8.0, 0.05 * l + 1.0);
      model.parts.push_back(Hull(l, b, f, 0.18, hull_c));
      const double h = top_or(f + std::min(18.0, 0.1 * l));
      box(-0.45 * b, f, -0.42 * l, 0.45 * b, h - 2.5, 0.28 * l, super_c);
      box(-0.5 * b, h - 2.5, 0.12 * l, 0.5 * b, h, 0.24 * l, super_c);  // bridge deck
      const Eigen::Vector3f band(0.1f, 0.25f, 0.45f);
      box(-0.12 * b, h - 2.5, -0.3 * l, 0.12 * b, h + 3.0, -0.2 * l, band);  // funnel
      point("bow", 0, f, 0.5 * l);
      point("stern", 0, f, -0.5 * l);
      point("bridge", 0, h, 0.18 * l);
      break;
    }
    case VesselType::kCargo:
    case VesselType::kTanker: {
      const bool tanker = spec.type == VesselType::kTanker;
      const double b = spec.beam_m > 0 ? spec.beam_m : l / (tanker ? 6.0 : 6.8);
      const double f = std::min(tanker ? 7.0 : 10.0, 0.045 * l + 1.0);
      model.parts.push_back(Hull(l, b, f, 0.12, hull_c));
      const double h = top_or(f + std::min(25.0, 0.11 * l + 3.0));
      const double z_aft = -0.5 * l + 0.04 * l, z_fwd = -0.5 * l + 0.15 * l;
      box(-0.42 * b, f, z_aft, 0.42 * b, h - 2.5, z_fwd, super_c);
      box(-0.5 * b, h - 2.5, z_fwd - 0.04 * l, 0.5 * b, h, z_fwd, super_c);  // bridge, wings
      box(-0.1 * b, f, z_aft - 0.02 * l, 0.1 * b, h + 2.0, z_aft + 0.02 * l, dark);  // funnel
      box(-0.03 * b, f, 0.36 * l, 0.03 * b, f + 0.1 * l, 0.37 * l, dark);            // foremast
      if (!tanker) {
        // Container stacks in three colours along the deck.
        const Eigen::Vector3f colors[3] = {
            {0.7f, 0.25f, 0.15f}, {0.2f, 0.35f, 0.55f}, {0.75f, 0.7f, 0.6f}};
        const double stack_h = std::min(12.0, 0.05 * l + 2.0);
        for (int i = 0; i < 4; ++i) {
          const double z0 = z_fwd + 0.03 * l + i * 0.17 * l;
          box(-0.42 * b, f, z0, 0.42 * b, f + stack_h * (i % 2 ? 0.8 : 1.0), z0 + 0.15 * l,
              colors[i % 3]);
        }
      }
      point("bow", 0, f, 0.5 * l);
      point("stern", 0, f, -0.5 * l);
      point("bridge", 0, h, z_fwd - 0.02 * l);
      point("mast_top", 0, f + 0.1 * l, 0.365 * l);
      break;
    }
  }
  model.box_min = model.parts.front().box_min;
  model.box_max = model.parts.front().box_max;
  for (const ConvexPart& part : model.parts) {
    model.box_min = model.box_min.cwiseMin(part.box_min);
    model.box_max = model.box_max.cwiseMax(part.box_max);
  }
  return model;
}

namespace {

bool HitsBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& o,
             const Eigen::Vector3d& inv_dir, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    double ta = (lo[a] - o[a]) * inv_dir[a], tb = (hi[a] - o[a]) * inv_dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

std::optional<RayHit> IntersectVessel(const VesselModel& model, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& dir) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d inv_dir(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  if (!HitsBox(model.box_min, model.box_max, origin, inv_dir, kInf)) return std::nullopt;
  std::optional<RayHit> best;
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const ConvexPart& part = model.parts[p];
    const double t_limit = best ? best->t : kInf;
    if (!HitsBox(part.box_min, part.box_max, origin, inv_dir, t_limit)) continue;
    double t_enter = 0.0, t_exit = t_limit;
    int enter_plane = -1;
    bool miss = false;
    for (size_t i = 0; i < part.planes.size() && !miss; ++i) {
      const Eigen::Vector4d& pl = part.planes[i];
      const Eigen::Vector3d n = pl.head<3>();
      const double denom = n.dot(dir);
      const double dist = pl[3] - n.dot(origin);
      if (std::abs(denom) < 1e-15) {
        miss = dist < 0.0;
        continue;
      }
      const double t = dist / denom;
      if (denom < 0.0) {
        if (t > t_enter) {
          t_enter = t;
          enter_plane = static_cast<int>(i);
        }
      } else {
        t_exit = std::min(t_exit, t);
      }
      miss = t_enter > t_exit;
    }
    if (miss || enter_plane < 0) continue;
    best = RayHit{t_enter, part.planes[enter_plane].head<3>(), static_cast<int>(p)};
  }
  return best;
}

}  // namespace lookout
