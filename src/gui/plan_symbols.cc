#include "gui/plan_symbols.h"

#include "gui/display_format.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lookout::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d OnCircle(const Eigen::Vector2d& centre, double radius_m, double angle_rad) {
  return centre + radius_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad));
}

// Velocity in plan coordinates from a course clockwise from own heading and a speed.
Eigen::Vector2d Velocity(double course_deg, double speed_kn) {
  const double a = course_deg * kPi / 180.0;
  return speed_kn * kMetresPerSecondPerKnot * Eigen::Vector2d(std::sin(a), std::cos(a));
}

// Digits on a 0.6 x 1 cell (x right, y up), as polylines.
const std::vector<Polyline>& DigitStrokes(int digit) {
  using P = Eigen::Vector2d;
  static const std::vector<Polyline> kDigits[10] = {
      {{P(0.15, 0), P(0.45, 0), P(0.6, 0.15), P(0.6, 0.85), P(0.45, 1), P(0.15, 1), P(0, 0.85),
        P(0, 0.15), P(0.15, 0)}},
      {{P(0.1, 0.8), P(0.3, 1), P(0.3, 0)}, {P(0.1, 0), P(0.5, 0)}},
      {{P(0, 0.85), P(0.15, 1), P(0.45, 1), P(0.6, 0.85), P(0.6, 0.6), P(0, 0), P(0.6, 0)}},
      {{P(0, 0.85), P(0.15, 1), P(0.45, 1), P(0.6, 0.85), P(0.6, 0.65), P(0.45, 0.5), P(0.2, 0.5)},
       {P(0.45, 0.5), P(0.6, 0.35), P(0.6, 0.15), P(0.45, 0), P(0.15, 0), P(0, 0.15)}},
      {{P(0.45, 0), P(0.45, 1), P(0, 0.3), P(0.6, 0.3)}},
      {{P(0.6, 1), P(0, 1), P(0, 0.55), P(0.4, 0.55), P(0.6, 0.4), P(0.6, 0.15), P(0.45, 0),
        P(0.1, 0), P(0, 0.1)}},
      {{P(0.55, 1), P(0.2, 1), P(0, 0.8), P(0, 0.15), P(0.15, 0), P(0.45, 0), P(0.6, 0.15),
        P(0.6, 0.4), P(0.45, 0.55), P(0, 0.55)}},
      {{P(0, 1), P(0.6, 1), P(0.2, 0)}},
      {{P(0.15, 0.5), P(0, 0.65), P(0, 0.85), P(0.15, 1), P(0.45, 1), P(0.6, 0.85), P(0.6, 0.65),
        P(0.45, 0.5), P(0.15, 0.5), P(0, 0.35), P(0, 0.15), P(0.15, 0), P(0.45, 0), P(0.6, 0.15),
        P(0.6, 0.35), P(0.45, 0.5)}},
      {{P(0.6, 0.45), P(0.15, 0.45), P(0, 0.6), P(0, 0.85), P(0.15, 1), P(0.45, 1), P(0.6, 0.85),
        P(0.6, 0.2), P(0.4, 0), P(0.05, 0)}}};
  return kDigits[digit];
}

}  // namespace

std::vector<Polyline> StrokeNumber(int number, const Eigen::Vector2d& origin, double height_m) {
  constexpr double kAdvance = 0.9;  // cell width and spacing, in heights
  const std::string digits = std::to_string(std::abs(number));
  std::vector<Polyline> strokes;
  for (size_t i = 0; i < digits.size(); ++i) {
    const Eigen::Vector2d cell = origin + Eigen::Vector2d(kAdvance * height_m * i, 0.0);
    for (const Polyline& line : DigitStrokes(digits[i] - '0')) {
      Polyline placed;
      for (const Eigen::Vector2d& p : line) placed.push_back(cell + p * height_m);
      strokes.push_back(std::move(placed));
    }
  }
  return strokes;
}

Polyline Circle(const Eigen::Vector2d& centre, double radius_m, int segments) {
  Polyline line;
  line.reserve(static_cast<size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    line.push_back(OnCircle(centre, radius_m, 2.0 * kPi * i / segments));
  }
  return line;
}

std::vector<Polyline> BrokenCircle(const Eigen::Vector2d& centre, double radius_m) {
  std::vector<Polyline> arcs;
  constexpr int kArcs = 4;
  constexpr int kSegmentsPerArc = 6;
  constexpr double kArcShare = 0.6;  // of each quarter; the rest is the gap
  for (int arc = 0; arc < kArcs; ++arc) {
    const double start = 2.0 * kPi * (arc + (1.0 - kArcShare) / 2.0) / kArcs + kPi / 4.0;
    const double span = 2.0 * kPi * kArcShare / kArcs;
    Polyline line;
    for (int i = 0; i <= kSegmentsPerArc; ++i) {
      line.push_back(OnCircle(centre, radius_m, start + span * i / kSegmentsPerArc));
    }
    arcs.push_back(std::move(line));
  }
  return arcs;
}

std::vector<Polyline> Cross(const Eigen::Vector2d& centre, double half_size_m) {
  const double h = half_size_m;
  return {{centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, h)},
          {centre + Eigen::Vector2d(-h, h), centre + Eigen::Vector2d(h, -h)}};
}

std::vector<Polyline> SquareCorners(const Eigen::Vector2d& centre, double half_size_m) {
  const double h = half_size_m;
  const double leg = h * 0.5;
  std::vector<Polyline> corners;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector2d corner = centre + Eigen::Vector2d(sx * h, sy * h);
      corners.push_back({corner - Eigen::Vector2d(sx * leg, 0.0), corner,
                         corner - Eigen::Vector2d(0.0, sy * leg)});
    }
  }
  return corners;
}

std::vector<Polyline> AisTriangle(const Eigen::Vector2d& centre, double heading_deg,
                                  double size_m) {
  const double a = heading_deg * kPi / 180.0;
  const Eigen::Vector2d ahead(std::sin(a), std::cos(a));
  const Eigen::Vector2d right(ahead.y(), -ahead.x());
  const Eigen::Vector2d apex = centre + ahead * (size_m * 0.6);
  const Eigen::Vector2d base = centre - ahead * (size_m * 0.4);
  const Eigen::Vector2d half = right * (size_m * 0.35);
  return {{apex, base + half, base - half, apex}, {apex, apex + ahead * (size_m * 2.0)}};
}

std::vector<Polyline> VectorCone(const Eigen::Vector2d& from, const Eigen::Vector2d& tip,
                                 double spread_deg) {
  const Eigen::Vector2d d = tip - from;
  std::vector<Polyline> sides;
  for (const double sign : {-1.0, 1.0}) {
    const double a = sign * spread_deg * kPi / 180.0;
    const Eigen::Vector2d turned(d.x() * std::cos(a) + d.y() * std::sin(a),
                                 -d.x() * std::sin(a) + d.y() * std::cos(a));
    sides.push_back({from, from + turned});
  }
  return sides;
}

std::vector<Polyline> Dashes(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double dash_m,
                             double gap_m) {
  std::vector<Polyline> dashes;
  const double length = (b - a).norm();
  if (!(length > 0.0) || !(dash_m > 0.0)) return dashes;
  const Eigen::Vector2d dir = (b - a) / length;
  for (double s = 0.0; s < length; s += dash_m + gap_m) {
    dashes.push_back({a + dir * s, a + dir * std::min(length, s + dash_m)});
  }
  return dashes;
}

std::vector<Polyline> GuardZoneOutline(double min_range_m, double max_range_m, double from_deg,
                                       double to_deg, double clip_radius_m) {
  const auto at = [](double bearing_deg, double r) {
    const double a = bearing_deg * kPi / 180.0;
    return Eigen::Vector2d(r * std::sin(a), r * std::cos(a));
  };
  double width = std::fmod(std::fmod(to_deg - from_deg, 360.0) + 360.0, 360.0);
  const bool all_round = width == 0.0;
  if (all_round) width = 360.0;
  const int segments = std::max(8, static_cast<int>(std::ceil(width / 2.5)));
  std::vector<Polyline> lines;
  for (const double r : {min_range_m, max_range_m}) {
    if (!(r > 0.0) || r > clip_radius_m) continue;
    Polyline arc;
    for (int i = 0; i <= segments; ++i) arc.push_back(at(from_deg + width * i / segments, r));
    lines.push_back(std::move(arc));
  }
  if (!all_round) {
    const double inner = std::min(min_range_m, clip_radius_m);
    const double outer = std::min(max_range_m, clip_radius_m);
    if (outer > inner) {
      for (const double edge : {from_deg, to_deg})
        lines.push_back({at(edge, inner), at(edge, outer)});
    }
  }
  return lines;
}

std::optional<Polyline> ClipToDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double radius_m) {
  // |a + t (b - a)|^2 = r^2 for t in [0, 1].
  const Eigen::Vector2d d = b - a;
  const double qa = d.squaredNorm();
  const double qb = 2.0 * a.dot(d);
  const double qc = a.squaredNorm() - radius_m * radius_m;
  if (qa <= 0.0) return qc <= 0.0 ? std::optional<Polyline>(Polyline{a, b}) : std::nullopt;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc <= 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  const double t0 = std::max(0.0, (-qb - root) / (2.0 * qa));
  const double t1 = std::min(1.0, (-qb + root) / (2.0 * qa));
  if (t0 >= t1) return std::nullopt;
  return Polyline{a + d * t0, a + d * t1};
}

Eigen::Vector2d PlanPosition(const Target& target) { return target.xz_m; }

std::optional<Eigen::Vector2d> VectorTip(const Target& target, double vector_time_s,
                                         bool true_motion) {
  const double course = true_motion ? target.course_deg : target.rel_course_deg;
  const double speed = true_motion ? target.speed_kn : target.rel_speed_kn;
  if (!std::isfinite(course) || !std::isfinite(speed)) return std::nullopt;
  return PlanPosition(target) + Velocity(course, speed) * vector_time_s;
}

std::optional<Eigen::Vector2d> CpaPoint(const Target& target) {
  if (!std::isfinite(target.tcpa_s) || target.tcpa_s < 0.0 ||
      !target.velocity_rel_mps.allFinite()) {
    return std::nullopt;
  }
  return PlanPosition(target) + target.velocity_rel_mps * target.tcpa_s;
}

}  // namespace lookout::gui
