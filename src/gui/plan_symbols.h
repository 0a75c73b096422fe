#pragma once

#include "core/track/target.h"

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lookout::gui {

// Plan coordinates: metres, x = world X (starboard), y = world Z (ahead), so with own ship at
// the origin and +y up the picture is head-up.
using Polyline = std::vector<Eigen::Vector2d>;

// Symbol outlines in the IEC 62288 / 62388 manner, sized in metres (callers convert from
// screen pixels at the current scale so symbols keep their size on screen).
Polyline Circle(const Eigen::Vector2d& centre, double radius_m, int segments = 32);
// Acquiring: a broken circle, four arcs with gaps between them.
std::vector<Polyline> BrokenCircle(const Eigen::Vector2d& centre, double radius_m);
// Lost: two crossed lines through the symbol.
std::vector<Polyline> Cross(const Eigen::Vector2d& centre, double half_size_m);
// Selected: the four corners of a square around the symbol.
std::vector<Polyline> SquareCorners(const Eigen::Vector2d& centre, double half_size_m);
// An AIS target (IEC 62288): an isosceles triangle about `centre` whose apex points along
// `heading_deg` (clockwise from own heading, plan y up), `size_m` long, and its heading line
// twice as long ahead of the apex.
std::vector<Polyline> AisTriangle(const Eigen::Vector2d& centre, double heading_deg, double size_m);
// The uncertainty of a valid vector: two lines from `from` to the tip turned by ±`spread_deg`
// about `from` (a cone of the course's ±2 s.d.).
std::vector<Polyline> VectorCone(const Eigen::Vector2d& from, const Eigen::Vector2d& tip,
                                 double spread_deg);
// A dashed line from `a` to `b`.
std::vector<Polyline> Dashes(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double dash_m,
                             double gap_m);

// The decimal digits of `number` as strokes, `height_m` tall, from the bottom-left corner
// `origin`: target numbers drawn with the symbols in one batch instead of one VTK text actor
// each (text actors cost half the plan view's draw time with 40 targets).
std::vector<Polyline> StrokeNumber(int number, const Eigen::Vector2d& origin, double height_m);

// The outline of a guard zone: arcs at both ranges over the sector from `from_deg` clockwise
// to `to_deg` (bearings clockwise from ahead; equal: all round) and, for a sector, its two
// radial edges; nothing beyond `clip_radius_m` (the plan's outer ring).
std::vector<Polyline> GuardZoneOutline(double min_range_m, double max_range_m, double from_deg,
                                       double to_deg, double clip_radius_m);

// The part of segment a-b inside the disc of `radius_m` about own ship; nullopt when none.
std::optional<Polyline> ClipToDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double radius_m);

// Where the target is in plan coordinates.
Eigen::Vector2d PlanPosition(const Target& target);
// Tip of the course/speed vector after `vector_time_s`: true (over ground) or relative motion;
// nullopt while course and speed are unknown.
std::optional<Eigen::Vector2d> VectorTip(const Target& target, double vector_time_s,
                                         bool true_motion);
// The closest point of approach, from the relative motion; nullopt when unknown or passed.
std::optional<Eigen::Vector2d> CpaPoint(const Target& target);

}  // namespace lookout::gui
