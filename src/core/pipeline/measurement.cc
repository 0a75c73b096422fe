#include "core/pipeline/measurement.h"

#include "core/geometry/earth.h"
#include "core/geometry/horizon_geometry.h"
#include "core/util/check.h"
#include "core/util/frame_memory.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <Eigen/Dense>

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
  LOOKOUT_CHECK(smooth_within_deg >= 0.0 && smooth_within_deg <= 90.0)
      << "smooth_within_deg must be in [0, 90], got " << smooth_within_deg;
  LOOKOUT_CHECK(std::isfinite(min_height_m) && min_height_m >= -10.0 && min_height_m <= 50.0)
      << "min_height_m must be in [-10, 50], got " << min_height_m;
}

StereoMeasurement::StereoMeasurement(const StereoRig& rig)
    : rectification_(rig),
      calibrated_camera_from_ship_{rig.left.CameraFromShip(), rig.right.CameraFromShip()},
      left_position_ship_m_(rig.left.position_ship_m),
      height_m_(rig.HeightM()) {
  RetainFrameMemory();  // the buffers of every frame, rectified and filtered, are reused
}

double StereoMeasurement::SeaDisparity(const SeaView& sea, double u, double v) const {
  const Eigen::Vector3d eye = sea.left.center_world();
  const Eigen::Vector3d dir = sea.left.Unproject(Eigen::Vector2d(u, v));
  const std::optional<double> t = IntersectSea(eye, dir);
  if (!t) return 0.0;
  const Eigen::Vector3d in_rect =
      sea.left.camera_from_world() * (eye + *t * dir - sea.center_world);
  return rectification_.focal_px() * rectification_.baseline_m() / in_rect.z();
}

int StereoMeasurement::SearchBottom(const SeaView& sea, const MeasurementOptions& options) const {
  const int height = rectification_.intrinsics().height_px;
  const int top = std::min(options.band_top_px, height);
  int bottom = options.band_bottom_px < 0 ? height : std::min(options.band_bottom_px, height);
  if (!options.bound_by_sea) return bottom;
  // Up from the bottom, drop rows whose sea is nearer than min_range_m at both ends and the
  // middle (the row's sea distance varies monotonically across it).
  const double nearest =
      rectification_.focal_px() * rectification_.baseline_m() / options.match.min_range_m;
  const double w = rectification_.intrinsics().width_px - 1.0;
  while (bottom > top) {
    const double v = bottom - 1.0;
    if (std::min({SeaDisparity(sea, 0.0, v), SeaDisparity(sea, 0.5 * w, v),
                  SeaDisparity(sea, w, v)}) <= nearest) {
      break;
    }
    --bottom;
  }
  return bottom;
}

cv::Range StereoMeasurement::SmoothingRows(const SeaView& sea, const MeasurementOptions& options,
                                           const cv::Range& rows) const {
  if (options.smooth_within_deg <= 0.0) return cv::Range::all();
  // The sea-sky line at both ends of the rows (no horizon in view: nothing to smooth for).
  const std::optional<double> a = HorizonRowAt(sea.left, 0.0);
  const std::optional<double> b =
      HorizonRowAt(sea.left, rectification_.intrinsics().width_px - 1.0);
  if (!a || !b) return cv::Range(0, 0);
  const double margin = rectification_.focal_px() * std::tan(DegToRad(options.smooth_within_deg));
  const auto in_band = [&rows](double row) {
    return std::clamp(static_cast<int>(row) - rows.start, 0, rows.size());
  };
  return cv::Range(in_band(std::min(*a, *b) - margin), in_band(std::max(*a, *b) + margin));
}

MeasuredPoint StereoMeasurement::Locate(const StereoMatch& match,
                                        const Eigen::Matrix3d& world_from_ship) const {
  MeasuredPoint p;
  p.match = match;
  const Eigen::Vector2d rect(match.u, match.v);
  p.left_px = rectification_.ToOriginal(Side::kLeft, rect);
  p.world_m = world_from_ship * rectification_.TriangulateShip(rect, match.disparity_px);
  p.height_m = (p.world_m - EarthCenterWorld()).norm() - kEarthRadiusM;
  p.range_m = std::hypot(p.world_m.x(), p.world_m.z());
  p.bearing_deg = std::fmod(RadToDeg(std::atan2(p.world_m.x(), p.world_m.z())) + 360.0, 360.0);
  return p;
}

void StereoMeasurement::RectifyRows(Side side, const cv::Range& image_rows) {
  LazyView& view = view_[static_cast<int>(side)];
  const int from = std::max(image_rows.start, last_rows_.start);
  const int to = std::min(image_rows.end, last_rows_.end);
  for (int v = from; v < to;) {
    if (view.done[v]) {
      ++v;
      continue;
    }
    int end = v;
    while (end < to && !view.done[end]) view.done[end++] = 1;
    const cv::Range run(v, end);
    rectification_.Rectify(side, view.original, run, view.turn, &view.rectified);
    if (!view.table.empty()) {
      cv::Mat rows = view.rectified.rowRange(run);
      cv::LUT(rows, view.table, rows);
    }
    v = end;
  }
}

void StereoMeasurement::RectifySearchedRows(const std::vector<PointSearch>& plans,
                                            const std::vector<SalientPoint>& points, int half) {
  // Marked first, then rectified in runs, so that each run is one remap.
  std::vector<char> needed(last_rows_.size(), 0);
  for (size_t k = 0; k < plans.size(); ++k) {
    if (plans[k].decision != SearchDecision::kSearch) continue;
    const int v = points[k].v;  // in the rows read
    std::fill(needed.begin() + std::max(0, v - half),
              needed.begin() + std::min(last_rows_.size(), v + half + 1), 1);
  }
  for (int v = 0; v < last_rows_.size();) {
    int end = v;
    while (end < last_rows_.size() && needed[end]) ++end;
    if (end > v) RectifyRows(Side::kRight, cv::Range(last_rows_.start + v, last_rows_.start + end));
    v = end + 1;
  }
}

std::optional<MeasuredPoint> StereoMeasurement::MeasurePoint(const Eigen::Vector2d& rect_px,
                                                             const MeasurementOptions& options) {
  const int v = static_cast<int>(std::lround(rect_px.y()));
  if (last_left_match_.empty() || v < last_rows_.start || v >= last_rows_.end) return std::nullopt;
  const int half = options.match.window_px / 2;
  RectifyRows(Side::kRight, cv::Range(v - half, v + half + 1));
  MatchOptions match = options.match;
  match.min_row_support = 0;  // a single point has no neighbours on other rows
  SalientPoint point;
  point.u = static_cast<float>(rect_px.x());
  point.v = v - last_rows_.start;
  const MatchResult r = MatchSalientPoints(last_left_match_, last_right_match_, {point}, match,
                                           rectification_.focal_px(), rectification_.baseline_m());
  if (r.matches.empty() || r.matches[0].disparity_px <= 0.0f) return std::nullopt;
  StereoMatch m = r.matches[0];
  m.v += last_rows_.start;
  return Locate(m, last_world_from_ship_);
}

FrameResult StereoMeasurement::Measure(const StereoFrame& frame, const RigPose& pose,
                                       const MeasurementOptions& options) {
  const Attitude& attitude = pose.attitude;
  options.Check();
  StageClock clock;
  FrameResult result;
  result.frame_index = frame.index;
  result.time_s = frame.left_time_s;
  result.attitude = attitude;
  const int height = rectification_.intrinsics().height_px;
  const Eigen::Matrix3d world_from_ship = WorldFromShip(attitude);
  const SeaView sea{Camera(rectification_.intrinsics(), Distortion{},
                           (world_from_ship * rectification_.ship_from_rect()).transpose(),
                           world_from_ship * left_position_ship_m_),
                    world_from_ship * rectification_.center_ship_m()};
  const int top = std::min(options.band_top_px, height);
  const int bottom = SearchBottom(sea, options);
  result.band_top_px = top;
  result.band_bottom_px = bottom;
  // Rows the SSD windows and filters read around the band.
  const int margin = options.match.window_px / 2 + SmoothingMarginRows(options.smoothing) + 2;
  const cv::Range rows(std::max(0, top - margin), std::min(height, bottom + margin));
  Eigen::Matrix3d turn[2];
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    const std::optional<Eigen::Vector3d>& phi = pose.phi_deg[s];
    turn[s] =
        phi ? Eigen::Matrix3d(CameraFromShip(*phi) * calibrated_camera_from_ship_[s].transpose())
            : Eigen::Matrix3d::Identity();
  }
  last_rows_ = rows;
  for (Side side : {Side::kLeft, Side::kRight}) {
    LazyView& view = view_[static_cast<int>(side)];
    view.original = side == Side::kLeft ? frame.left : frame.right;
    view.turn = turn[static_cast<int>(side)];
    view.done.assign(height, 0);
    rectification_.Rectify(side, view.original, cv::Range(0, 0), view.turn,
                           &view.rectified);  // checks, allocates
  }
  // Eq. (3-1)'s means over the rows read, from the original images (both alike, before any
  // warp), on every 4th row: a band of sea and sky has hundreds.
  view_[1].table = options.adjust_colors ? ColorAdjustmentTable(BandMean(frame.left, rows, 4),
                                                                BandMean(frame.right, rows, 4), 3)
                                         : cv::Mat();
  // The left image on every row read (detection scans them all); the right one as matching
  // needs its rows.
  RectifyRows(Side::kLeft, rows);
  if (options.strategy == MatchStrategy::kFilteredToFiltered) RectifyRows(Side::kRight, rows);
  result.times.rectify_ms = clock.Lap();

  // From here on, work on the rows read (`rows`) only: views, row 0 = rows.start.
  const cv::Mat left_band = view_[0].rectified.rowRange(rows);
  const cv::Mat right_band = view_[1].rectified.rowRange(rows);
  const cv::Range smooth_rows = SmoothingRows(sea, options, rows);
  const cv::Mat detect_on =
      Smooth(ExtractChannel(left_band, options.channel), options.smoothing, smooth_rows);
  const cv::Mat left_for_match = options.strategy == MatchStrategy::kRawToRaw
                                     ? left_band
                                     : Smooth(left_band, options.smoothing);
  // A filtered right image has all its rows: the filter reads around each.
  const cv::Mat right_for_match = options.strategy == MatchStrategy::kFilteredToFiltered
                                      ? Smooth(right_band, options.smoothing)
                                      : right_band;
  result.times.preprocess_ms = clock.Lap();

  result.salient = DetectSalientPoints(detect_on, options.salient,
                                       cv::Range(top - rows.start, bottom - rows.start));
  result.times.detect_ms = clock.Lap();

  std::vector<float> lowest;
  if (options.bound_by_sea) {
    // A point at least min_height_m above the sea stands nearer than the sea behind it by the
    // factor h / (h - min_height_m) (small angles); half a pixel of slack for matching error.
    const double raise = options.min_height_m > 0.0 && options.min_height_m < height_m_
                             ? height_m_ / (height_m_ - options.min_height_m)
                             : 1.0;
    lowest.reserve(result.salient.size());
    for (const SalientPoint& p : result.salient) {
      const double behind = SeaDisparity(sea, std::round(p.u), p.v + rows.start);
      lowest.push_back(static_cast<float>(behind * raise - 0.5));
    }
  }
  const std::vector<PointSearch> plans =
      PlanSearches(left_for_match, result.salient, options.match, rectification_.focal_px(),
                   rectification_.baseline_m(), options.bound_by_sea ? &lowest : nullptr);
  RectifySearchedRows(plans, result.salient, options.match.window_px / 2);
  MatchResult matched =
      MatchPlanned(left_for_match, right_for_match, result.salient, plans, options.match);
  // Back to whole-image rows.
  for (SalientPoint& p : result.salient) p.v += rows.start;
  for (StereoMatch& m : matched.matches) m.v += rows.start;
  result.match_stats = matched.stats;
  result.times.match_ms = clock.Lap();

  result.points.reserve(matched.matches.size());
  for (const StereoMatch& m : matched.matches) {
    if (m.disparity_px <= 0.0f) continue;  // at or beyond infinity: no position
    const MeasuredPoint p = Locate(m, world_from_ship);
    if (p.height_m < options.min_height_m) {
      ++result.sea_surface_points;
      continue;
    }
    result.points.push_back(p);
  }
  last_left_match_ = left_for_match;
  last_right_match_ = right_for_match;
  last_world_from_ship_ = world_from_ship;
  result.times.triangulate_ms = clock.Lap();
  result.times.total_ms = result.times.rectify_ms + result.times.preprocess_ms +
                          result.times.detect_ms + result.times.match_ms +
                          result.times.triangulate_ms;
  return result;
}

}  // namespace lookout
