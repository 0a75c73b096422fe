#include "core/track/target_motion.h"

#include "core/geometry/rotation.h"
#include "core/track/encounter.h"
#include "core/track/tracker.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout {
namespace {

double CourseDeg(const Eigen::Vector2d& v) {
  return std::fmod(RadToDeg(std::atan2(v.x(), v.y())) + 360.0, 360.0);
}

}  // namespace

void DescribeMotion(const ConstantVelocityKalman& filter,
                    const std::optional<Eigen::Vector2d>& own_velocity_mps, bool motion_known,
                    const Eigen::Vector2d& centre_offset_m, Target* target) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector2d p = filter.position() + centre_offset_m;
  const Eigen::Matrix4d& cov = filter.covariance();
  target->xz_m = p;
  target->covariance = cov;
  target->range_m = p.norm();
  target->bearing_deg = CourseDeg(p);
  const Eigen::Vector2d along = p.normalized();
  target->range_sd_m = std::sqrt(std::max(0.0, along.dot(cov.topLeftCorner<2, 2>() * along)));
  if (!motion_known) {
    target->true_motion_valid = own_velocity_mps.has_value();
    target->velocity_rel_mps.setZero();
    target->course_deg = target->speed_kn = target->course_sd_deg = target->speed_sd_kn = kNan;
    target->rel_course_deg = target->rel_speed_kn = kNan;
    target->cpa_m = target->tcpa_s = target->bcr_m = target->bct_s = kNan;
    return;
  }
  target->true_motion_valid = own_velocity_mps.has_value();
  const Eigen::Vector2d v_true = filter.velocity();
  const Eigen::Vector2d v_rel = v_true - own_velocity_mps.value_or(Eigen::Vector2d::Zero());
  const Eigen::Matrix2d v_cov = cov.bottomRightCorner<2, 2>();
  target->velocity_rel_mps = v_rel;
  target->rel_speed_kn = v_rel.norm() / kKnotMps;
  target->rel_course_deg = CourseDeg(v_rel);
  const double speed = v_true.norm();
  target->speed_kn = speed / kKnotMps;
  target->course_deg = CourseDeg(v_true);
  if (speed > 1e-6) {
    // First-order propagation: along the velocity for speed, across it for course.
    const Eigen::Vector2d unit = v_true / speed;
    const Eigen::Vector2d across(unit.y(), -unit.x());
    target->speed_sd_kn = std::sqrt(std::max(0.0, unit.dot(v_cov * unit))) / kKnotMps;
    target->course_sd_deg = RadToDeg(std::sqrt(std::max(0.0, across.dot(v_cov * across))) / speed);
  } else {
    target->speed_sd_kn = std::sqrt(v_cov.trace() / 2.0) / kKnotMps;
    target->course_sd_deg = 180.0;
  }
  const Encounter e = ComputeEncounter(p, v_rel);
  target->cpa_m = e.cpa_m;
  target->tcpa_s = e.tcpa_s;
  target->bcr_m = e.bcr_m;
  target->bct_s = e.bct_s;
}

bool VectorValid(const Target& t, const TrackerOptions& o) {
  if (t.state == TrackState::kAcquiring || !std::isfinite(t.speed_kn)) return false;
  const double velocity_sd_kn =
      std::sqrt(std::max(0.0, t.covariance(2, 2) + t.covariance(3, 3))) / kKnotMps;
  if (!(velocity_sd_kn <= o.vector_max_velocity_sd_kn)) return false;
  return t.speed_kn < o.vector_course_speed_kn || t.course_sd_deg <= o.vector_max_course_sd_deg;
}

}  // namespace lookout
