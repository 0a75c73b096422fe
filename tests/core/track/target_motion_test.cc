#include "core/track/target_motion.h"

#include "core/track/tracker.h"
#include "core/util/units.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

Target Making12Knots(double velocity_sd_mps, double course_sd_deg) {
  Target t;
  t.state = TrackState::kTracking;
  t.speed_kn = 12.0;
  t.course_sd_deg = course_sd_deg;
  t.covariance(2, 2) = t.covariance(3, 3) = 0.5 * velocity_sd_mps * velocity_sd_mps;
  return t;
}

TEST(VectorValid, OnceVelocityAndCourseAreKnownToTheBounds) {
  const TrackerOptions o;  // 1 kn, 10 deg, course needed from 3 kn
  EXPECT_TRUE(VectorValid(Making12Knots(0.2, 2.0), o));
  EXPECT_FALSE(VectorValid(Making12Knots(0.2, 25.0), o));                  // course still noise
  EXPECT_FALSE(VectorValid(Making12Knots(1.0 * kKnotMps * 1.5, 2.0), o));  // 1.5 kn s.d.
  Target acquiring = Making12Knots(0.2, 2.0);
  acquiring.state = TrackState::kAcquiring;
  EXPECT_FALSE(VectorValid(acquiring, o));
  // A buoy: no course to speak of, its (zero) speed known well: a valid vector.
  Target buoy = Making12Knots(0.2, 90.0);
  buoy.speed_kn = 0.2;
  EXPECT_TRUE(VectorValid(buoy, o));
}

}  // namespace
}  // namespace lookout
