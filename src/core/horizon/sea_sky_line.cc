#include "core/horizon/sea_sky_line.h"

#include "core/horizon/horizon_edges.h"
#include "core/horizon/horizon_hough.h"
#include "core/horizon/horizon_refine.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>

namespace lookout {
namespace {

constexpr double kRadToDeg = 180.0 / CV_PI;

// Written so that NaN fails too.
void CheckRange(double value, double lo, double hi, const char* field, const char* unit = "") {
  LOOKOUT_CHECK(value >= lo && value <= hi) << "sea_sky_line." << field << " must be in [" << lo
                                            << ", " << hi << "]" << unit << ", got " << value;
}
void CheckOpenLow(double value, double lo, double hi, const char* field, const char* unit = "") {
  LOOKOUT_CHECK(value > lo && value <= hi) << "sea_sky_line." << field << " must be in (" << lo
                                           << ", " << hi << "]" << unit << ", got " << value;
}

SeaSkyLine NotFound(const std::string& reason) {
  SeaSkyLine line;
  line.reason = reason;
  return line;
}

// Refines `line` at full resolution and decides whether it is the sea-sky line.
SeaSkyLine RefineLine(const cv::Mat& image, double u0, const ImageLine& start,
                      double half_height_px, int hough_polarity, const SeaSkyLineOptions& options) {
  const int polarity = options.refine_either_sign ? 0 : hough_polarity;
  const ColumnScan wide = MeasureColumnEdges(image, u0, start, half_height_px, polarity, options);
  if (wide.columns_in_view < 16) return NotFound("the line leaves the image");
  const RobustLineFit first = FitLineRansac(wide.edges, u0, start, options);
  // Of all measured columns, not only those in view: a line that only clips a corner of the
  // image (waves under a camera pitched down) is no sea-sky line.
  const double share = double(first.inliers) / std::max(1, wide.columns_measured);
  if (!first.ok || share < options.min_inlier_share) {
    return NotFound("too few columns on the line (a ship, land or waves hide it)");
  }
  // Second pass in a narrow band around the first fit: an edge a few pixels off (a hull, a wave
  // crest) that won a column in the wide window no longer can.
  const ColumnScan narrow =
      MeasureColumnEdges(image, u0, first.line, options.final_half_height_px, polarity, options);
  const RobustLineFit fit = FitLineIrls(narrow.edges, u0, first.line, options);
  if (!fit.ok || fit.inliers < 2)
    return NotFound("too few columns on the line (a ship, land or waves hide it)");
  if (fit.rms_px > options.max_rms_px)
    return NotFound("edges not on a straight line (land or waves)");
  const double theta_deg = -std::atan(fit.line.slope) * kRadToDeg;
  if (std::abs(theta_deg) > options.max_theta_deg + 1.0)
    return NotFound("line steeper than max_theta_deg");
  SeaSkyLine out;
  out.found = true;
  out.theta_deg = theta_deg;
  out.v_px = fit.line.v_at_u0;
  out.inliers = fit.inliers;
  out.rms_px = fit.rms_px;
  std::vector<const ColumnEdge*> on_fit;
  for (const ColumnEdge& e : narrow.edges) {
    if (std::abs(e.v - fit.line.RowAt(e.u, u0)) <= options.inlier_threshold_px)
      on_fit.push_back(&e);
  }
  constexpr size_t kMaxSupport = 48;
  const size_t step = std::max<size_t>(1, (on_fit.size() + kMaxSupport - 1) / kMaxSupport);
  for (size_t i = 0; i < on_fit.size(); i += step)
    out.support.emplace_back(on_fit[i]->u, on_fit[i]->v);
  // Share of the columns on the line, lowered as the fit gets loose (halved at 1 px rms).
  const double on_line = std::min(1.0, double(fit.inliers) / std::max(1, narrow.columns_in_view));
  out.confidence = on_line / (1.0 + fit.rms_px * fit.rms_px);
  return out;
}

}  // namespace

void SeaSkyLineOptions::Check() const {
  LOOKOUT_CHECK(coarse_width_px >= 64 && coarse_width_px <= 4096)
      << "sea_sky_line.coarse_width_px must be in [64, 4096], got " << coarse_width_px;
  smoothing.Check();
  LOOKOUT_CHECK(threshold_mode == EdgeThresholdMode::kThreeLevel ||
                threshold_mode == EdgeThresholdMode::kContinuous)
      << "sea_sky_line.threshold_mode must be three_level or continuous (0, 1), got "
      << static_cast<int>(threshold_mode);
  CheckRange(contrast_percentile, 0.0, 20.0, "contrast_percentile", " %");
  CheckRange(low_contrast, 1.0, 255.0, "low_contrast");
  CheckRange(high_contrast, low_contrast, 255.0, "high_contrast");
  CheckOpenLow(threshold_ratio, 0.0, 4.0, "threshold_ratio");
  CheckRange(min_threshold, 1.0, 1000.0, "min_threshold");
  CheckRange(max_threshold, min_threshold, 1000.0, "max_threshold");
  CheckRange(orientation_tolerance_deg, 0.0, 90.0, "orientation_tolerance_deg", " deg");
  CheckOpenLow(max_theta_deg, 0.0, 45.0, "max_theta_deg", " deg");
  CheckRange(theta_step_deg, 0.05, 5.0, "theta_step_deg", " deg");
  CheckRange(rho_step_px, 0.25, 8.0, "rho_step_px", " px");
  CheckRange(min_edge_share, 0.0, 10.0, "min_edge_share");
  CheckRange(min_hough_coverage, 0.0, 1.0, "min_hough_coverage");
  LOOKOUT_CHECK(hough_candidates >= 1 && hough_candidates <= 64)
      << "sea_sky_line.hough_candidates must be in [1, 64], got " << hough_candidates;
  LOOKOUT_CHECK(column_step_px >= 0 && column_step_px <= 64)
      << "sea_sky_line.column_step_px must be in [0, 64], got " << column_step_px;
  LOOKOUT_CHECK(strip_half_width_px >= 0 && strip_half_width_px <= 8)
      << "sea_sky_line.strip_half_width_px must be in [0, 8], got " << strip_half_width_px;
  CheckRange(search_half_height_px, 0.0, 200.0, "search_half_height_px", " px");
  CheckRange(final_half_height_px, 1.0, 50.0, "final_half_height_px", " px");
  CheckOpenLow(first_edge_ratio, 0.0, 1.0, "first_edge_ratio");
  LOOKOUT_CHECK(ransac_iterations >= 0 && ransac_iterations <= 10000)
      << "sea_sky_line.ransac_iterations must be in [0, 10000], got " << ransac_iterations;
  CheckOpenLow(inlier_threshold_px, 0.0, 20.0, "inlier_threshold_px", " px");
  LOOKOUT_CHECK(robust_loss == RobustLoss::kTukey || robust_loss == RobustLoss::kHuber)
      << "sea_sky_line.robust_loss must be tukey or huber (0, 1), got "
      << static_cast<int>(robust_loss);
  CheckOpenLow(min_scale_px, 0.0, 10.0, "min_scale_px", " px");
  CheckRange(min_inlier_share, 0.0, 1.0, "min_inlier_share");
  CheckOpenLow(max_rms_px, 0.0, 20.0, "max_rms_px", " px");
  CheckRange(band_half_height_px, 2.0, 500.0, "band_half_height_px", " px");
  LOOKOUT_CHECK(max_predicted_frames >= 0 && max_predicted_frames <= 1000)
      << "sea_sky_line.max_predicted_frames must be in [0, 1000], got " << max_predicted_frames;
}

SeaSkyLineDetector::SeaSkyLineDetector(double u0) : u0_(u0) {}

void SeaSkyLineDetector::Reset() {
  last_.reset();
  before_last_.reset();
  frames_since_last_ = 0;
  last_gap_ = 1;
}

SeaSkyLine SeaSkyLineDetector::Detect(const cv::Mat& bgr, const SeaSkyLineOptions& options) {
  options.Check();
  LOOKOUT_CHECK(!bgr.empty() && (bgr.type() == CV_8UC3 || bgr.type() == CV_8UC1))
      << "sea-sky line: the image must be 8-bit BGR or grey and not empty, got type " << bgr.type()
      << " size " << bgr.cols << "x" << bgr.rows;
  SeaSkyLine result;
  bool searched_band = false;
  if (options.predict && last_ && options.refine) {
    // Constant velocity from the last two lines, over the frames since the last one.
    TrackedLine predicted = *last_;
    if (before_last_) {
      const double k = double(frames_since_last_) / last_gap_;
      predicted.v_at_u0 += k * (last_->v_at_u0 - before_last_->v_at_u0);
      predicted.slope += k * (last_->slope - before_last_->slope);
    }
    const double half = options.band_half_height_px * std::min(3, std::max(1, frames_since_last_));
    result = SearchBand(bgr, predicted, half, options);
    searched_band = true;
  }
  if (!result.found) {
    const SeaSkyLine full = SearchFullImage(bgr, options);
    if (full.found || !searched_band) result = full;
  }
  Remember(result, options.max_predicted_frames);
  return result;
}

SeaSkyLine SeaSkyLineDetector::SearchFullImage(const cv::Mat& image,
                                               const SeaSkyLineOptions& options) {
  const CoarseImage coarse = MakeCoarseImage(image, options);
  const HorizonEdges edges = DetectHorizonEdges(coarse.gray, options);
  if (double(edges.pixels.size()) < options.min_edge_share * coarse.gray.cols) {
    return NotFound("no edges (a uniform image, fog or too little contrast)");
  }
  const std::vector<HoughPeak> peaks =
      HoughSeaSkyLines(edges, coarse.gray.size(), options, options.hough_candidates);
  // ch. 7.3.6 takes the strongest line. Beyond it: of the strong lines, the one with smooth
  // sky above and textured sea below (swell bands and the edge of far waves make long lines
  // too), by its share of the columns times how many times more texture lies below it.
  const double s = coarse.scale, half_cell = (s - 1.0) / 2.0;
  const double xc = (coarse.gray.cols - 1) / 2.0, yc = (coarse.gray.rows - 1) / 2.0;
  // Coarse pixel x covers full columns [s x, s x + s): its centre is at u = s x + (s - 1) / 2.
  const auto full_resolution = [&](const HoughPeak& p) {
    ImageLine line;
    line.slope = p.SlopeDvDu();
    const double y_at_centre = yc + p.r / std::cos(p.theta_rad);  // from Eq. (7-11)
    line.v_at_u0 = s * y_at_centre + half_cell + line.slope * (u0_ - half_cell - s * xc);
    return line;
  };
  const int texture_band = std::max(4, image.rows / 60);
  HoughPeak peak;
  double best_score = -1.0;
  for (const HoughPeak& candidate : peaks) {
    if (candidate.coverage < options.min_hough_coverage) continue;
    const double ratio =
        peaks.size() == 1
            ? 1.0
            : TextureRatioBelowAbove(image, u0_, full_resolution(candidate), s + 1.0, texture_band);
    const double score = candidate.coverage * ratio;
    if (score > best_score) {
      best_score = score;
      peak = candidate;
    }
  }
  if (!peak.found) return NotFound("no long straight edge (land, fog, or only sea in view)");
  const ImageLine line = full_resolution(peak);
  if (!options.refine) {
    SeaSkyLine out;
    out.found = true;
    out.theta_deg = -peak.theta_rad * kRadToDeg;
    out.v_px = line.v_at_u0;
    out.inliers = peak.votes;
    out.confidence = peak.coverage;
    last_polarity_ = peak.polarity;
    return out;
  }
  // The coarse cell's reach at full resolution: r to within a cell and a half, θH to half a
  // step over half the width.
  const double half_height =
      options.search_half_height_px > 0.0
          ? options.search_half_height_px
          : s * (1.5 * options.rho_step_px + 1.0) +
                0.5 * image.cols * std::tan(options.theta_step_deg * CV_PI / 180.0) + 2.0;
  SeaSkyLine out = RefineLine(image, u0_, line, half_height, peak.polarity, options);
  if (out.found) last_polarity_ = peak.polarity;
  return out;
}

SeaSkyLine SeaSkyLineDetector::SearchBand(const cv::Mat& image, const TrackedLine& predicted,
                                          double half_height_px, const SeaSkyLineOptions& options) {
  const ImageLine line{predicted.v_at_u0, predicted.slope};
  return RefineLine(image, u0_, line, half_height_px, predicted.polarity, options);
}

void SeaSkyLineDetector::Remember(const SeaSkyLine& line, int max_predicted_frames) {
  if (!line.found) {
    ++frames_since_last_;
    if (frames_since_last_ > max_predicted_frames) Reset();
    return;
  }
  TrackedLine now;
  now.v_at_u0 = line.v_px;
  now.slope = -std::tan(line.theta_deg / kRadToDeg);
  now.polarity = last_polarity_;
  before_last_ = last_;
  last_gap_ = std::max(1, frames_since_last_);
  last_ = now;
  frames_since_last_ = 1;
}

}  // namespace lookout
