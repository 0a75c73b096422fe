#include "core/pipeline/measurement.h"

#include <chrono>
#include <cmath>

#include <Eigen/Dense>

#include "core/geometry/earth.h"
#include "core/util/check.h"

namespace lookout {
namespace {

class StageClock {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

void MeasurementOptions::Check() const {
  smoothing.Check();
  salient.Check();
  match.Check();
  LOOKOUT_CHECK(band_top_px >= 0) << "band_top_px must be >= 0, got " << band_top_px;
  LOOKOUT_CHECK(band_bottom_px == -1 || band_bottom_px > band_top_px)
      << "band_bottom_px must be -1 or below band_top_px, got " << band_bottom_px;
  LOOKOUT_CHECK(std::isfinite(min_height_m) && min_height_m >= -10.0 && min_height_m <= 50.0)
      << "min_height_m must be in [-10, 50], got " << min_height_m;
}

StereoMeasurement::StereoMeasurement(const StereoRig& rig) : rectification_(rig) {}

FrameResult StereoMeasurement::ProcessFrame(const StereoFrame& frame, const Attitude& attitude,
                                            const MeasurementOptions& options) {
  options.Check();
  StageClock clock;
  FrameResult result;
  result.frame_index = frame.index;
  result.time_s = frame.left_time_s;
  result.attitude = attitude;
  const int height = rectification_.intrinsics().height_px;
  const int top = std::min(options.band_top_px, height);
  const int bottom = options.band_bottom_px < 0 ? height : std::min(options.band_bottom_px, height);
  result.band_top_px = top;
  result.band_bottom_px = bottom;
  // Rows the SSD windows and filters read around the band.
  const int margin = options.match.window_px / 2 + options.smoothing.bilateral_diameter_px / 2 +
                     2 * options.smoothing.gaussian_passes + 4;
  const cv::Range rows(std::max(0, top - margin), std::min(height, bottom + margin));
  rectification_.Rectify(Side::kLeft, frame.left, rows, &left_rect_);
  rectification_.Rectify(Side::kRight, frame.right, rows, &right_rect_);
  result.times.rectify_ms = clock.Lap();

  // From here on, work on the rows read (`rows`) only: views, row 0 = rows.start.
  const cv::Mat left_band = left_rect_.rowRange(rows), right_band = right_rect_.rowRange(rows);
  cv::Mat right_for_match = right_band;
  if (options.adjust_colors) {
    right_for_match = AdjustColors(right_band, BandMean(left_band, cv::Range::all()),
                                   BandMean(right_band, cv::Range::all()));
  }
  const cv::Mat detect_on = Smooth(ExtractChannel(left_band, options.channel), options.smoothing);
  cv::Mat left_for_match = left_band;
  if (options.strategy != MatchStrategy::kRawToRaw) left_for_match = Smooth(left_band, options.smoothing);
  if (options.strategy == MatchStrategy::kFilteredToFiltered) {
    right_for_match = Smooth(right_for_match, options.smoothing);
  }
  result.times.preprocess_ms = clock.Lap();

  result.salient = DetectSalientPoints(detect_on, options.salient,
                                       cv::Range(top - rows.start, bottom - rows.start));
  result.times.detect_ms = clock.Lap();

  MatchResult matched = MatchSalientPoints(left_for_match, right_for_match, result.salient,
                                           options.match, rectification_.focal_px(),
                                           rectification_.baseline_m());
  // Back to whole-image rows.
  for (SalientPoint& p : result.salient) p.v += rows.start;
  for (StereoMatch& m : matched.matches) m.v += rows.start;
  result.match_stats = matched.stats;
  result.times.match_ms = clock.Lap();

  const Eigen::Matrix3d world_from_ship = WorldFromShip(attitude);
  result.points.reserve(matched.matches.size());
  for (const StereoMatch& m : matched.matches) {
    if (m.disparity_px <= 0.0f) continue;  // at or beyond infinity: no position
    MeasuredPoint p;
    p.match = m;
    const Eigen::Vector2d rect(m.u, m.v);
    p.left_px = rectification_.ToOriginal(Side::kLeft, rect);
    p.world_m = world_from_ship * rectification_.TriangulateShip(rect, m.disparity_px);
    p.height_m = (p.world_m - EarthCenterWorld()).norm() - kEarthRadiusM;
    if (p.height_m < options.min_height_m) {
      ++result.sea_surface_points;
      continue;
    }
    p.range_m = std::hypot(p.world_m.x(), p.world_m.z());
    p.bearing_deg = std::fmod(RadToDeg(std::atan2(p.world_m.x(), p.world_m.z())) + 360.0, 360.0);
    result.points.push_back(p);
  }
  result.times.triangulate_ms = clock.Lap();
  result.times.total_ms = result.times.rectify_ms + result.times.preprocess_ms +
                          result.times.detect_ms + result.times.match_ms + result.times.triangulate_ms;
  return result;
}

}  // namespace lookout
