// Surveyed points (x_m,y_m,z_m,u_px,v_px) and surveys without pixels (name,x_m,y_m,z_m), as
// the calibration wizards and `lookout calibrate points` read them from a surveyor.

#include "core/calib/surveyed_points.h"

#include "fuzz_harness.h"

namespace {

void CheckFinite(const std::vector<lookout::SurveyedPoint>& points) {
  for (const lookout::SurveyedPoint& p : points) {
    LOOKOUT_FUZZ_EXPECT(p.position_m.allFinite() && p.pixel.allFinite());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  std::vector<lookout::SurveyedPoint> points;
  if (lookout::fuzz::AcceptedOrNamed(
          [&] { points = lookout::ParseSurveyedPoints(text, "points.csv"); })) {
    CheckFinite(points);
  }
  if (lookout::fuzz::AcceptedOrNamed([&] { points = lookout::ParseSurvey(text, "survey.csv"); })) {
    CheckFinite(points);
  }
  return 0;
}
