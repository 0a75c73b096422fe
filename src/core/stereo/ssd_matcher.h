#pragma once

#include "core/detect/salient_points.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

enum class SubpixelMethod {
  kNone,              // integer disparities
  kParabola,          // Eq. (4-9), (4-10): parabola through R(-1), R(0), R(1)
  kParabolaGradient,  // then Gauss-Newton on both windows shifted half-way each, with cubic
                      // interpolation (beyond the dissertation: on simulated ships 0.06-0.07 px
                      // RMS against the parabola's 0.085)
};

struct MatchOptions {
  int window_px = 7;                  // SSD window side (Eq. 3-2), odd, 3..31
  double min_range_m = 150.0;         // nearest range searched: gives the largest disparity
  double max_range_m = 20000.0;       // farthest range searched: gives the smallest disparity
  double reverse_tolerance_px = 1.0;  // right-to-left check (Fig. 3-7): allowed difference
  double ambiguity_ratio = 0.5;       // reject when best SSD > ratio x a distinct second minimum
  double min_curvature = 4.0;         // reject flat minima: curvature per window pixel, grey^2
  // Reject when the best SSD exceeds this share of the template's own energy (its squared
  // deviations from its mean): a true match explains the texture, glitter that differs
  // between the views does not.
  double max_relative_ssd = 0.1;
  // Reject templates with more than this share of saturated pixels (2 of a 7x7 window): where
  // the sensor clips (sun glitter) the true pattern is unknown and windows match by accident.
  double max_saturated_share = 0.05;
  // ... unless at least this share of it is dark (no channel above half the clip level): a
  // hull against sun glitter. Such a template is matched with the glare cost (see
  // GlareSsd in ssd_matcher.cc). 1 turns this off.
  double glare_min_dark_share = 0.35;
  SubpixelMethod subpixel = SubpixelMethod::kParabolaGradient;
  // Keep a match only with this many others on the neighbouring rows (within 2 rows, 2 px,
  // 0.5 px of disparity): edges of hulls and masts run over many rows, a chance match between
  // sparkles does not. 0 turns the check off.
  int min_row_support = 2;
  // Throws lookout::Error naming the bad field.
  void Check() const;
};

// Keys, descriptions, units and ranges of MatchOptions (GUIDE §2).
const ParameterTable<MatchOptions>& MatchParameters();

// A verified correspondence in rectified images: left (u, v) matches right (u - disparity, v).
struct StereoMatch {
  int u = 0;                  // left column (template centre)
  int v = 0;                  // row
  float disparity_px = 0.0f;  // sub-pixel
  int polarity = 0;           // of the salient point it came from
  float ssd = 0.0f;           // SSD at the best whole-pixel disparity
  bool glare = false;         // matched with the glare cost (a saturated template)
};

// Why candidates were rejected, one count each (a candidate counts once, first reason).
struct MatchStats {
  int candidates = 0;
  int accepted = 0;
  int glare = 0;              // of them, matched with the glare cost (a hull in sun glitter)
  int near_border = 0;        // window or disparity range leaves the image
  int nothing_to_search = 0;  // the sea there is nearer than min_range_m: no target possible
  int at_range_limit = 0;     // best disparity on the edge of the searched range
  int flat = 0;               // no texture: the SSD minimum is too shallow
  int ambiguous = 0;          // repeated texture: a second minimum nearly as good
  int dissimilar = 0;         // even the best window differs too much (glitter, occlusion)
  int saturated = 0;          // too much of the template clipped by the sensor
  int unsupported = 0;        // no match like it on the neighbouring rows
  int reverse_failed = 0;     // right-to-left search lands elsewhere
};

struct MatchResult {
  std::vector<StereoMatch> matches;
  MatchStats stats;
};

// Disparity search range [min, max] in whole pixels for a focal length and baseline.
cv::Range DisparityRange(const MatchOptions& options, double focal_px, double baseline_m);

// Eq. (3-2) SSD over B, G, R in rectified 8-bit BGR images, along the scan line, for each salient
// point of the left image; reverse check, rejection of flat and ambiguous minima, sub-pixel.
// `lowest_disparity`, when given, holds per point the smallest disparity a real object can have
// there (it must stand in front of the sea seen behind it); the search starts at it.
MatchResult MatchSalientPoints(const cv::Mat& left, const cv::Mat& right,
                               const std::vector<SalientPoint>& points, const MatchOptions& options,
                               double focal_px, double baseline_m,
                               const std::vector<float>* lowest_disparity = nullptr);

// What matching decides about a salient point before it reads the right image.
enum class SearchDecision { kSearch, kNothingToSearch, kNearBorder, kSaturated };
struct PointSearch {
  SearchDecision decision = SearchDecision::kNearBorder;
  int u = 0;              // template column (the salient point's, rounded)
  cv::Range disparities;  // searched, when decision is kSearch
  bool glare = false;     // a saturated template with a dark part: searched with the glare cost
};
// MatchSalientPoints in two steps, so that a caller can prepare (rectify) only the right rows
// matching reads: PlanSearches makes the checks that need only the left image (window or range
// off the image, nothing to search, a saturated template); MatchPlanned then reads right rows
// p.v - window_px / 2 .. p.v + window_px / 2 for each point p planned kSearch, and no others.
std::vector<PointSearch> PlanSearches(const cv::Mat& left, const std::vector<SalientPoint>& points,
                                      const MatchOptions& options, double focal_px,
                                      double baseline_m,
                                      const std::vector<float>* lowest_disparity = nullptr);
MatchResult MatchPlanned(const cv::Mat& left, const cv::Mat& right,
                         const std::vector<SalientPoint>& points,
                         const std::vector<PointSearch>& plans, const MatchOptions& options);

// Eq. (4-10): the parabola's vertex offset from R(-1), R(0), R(1).
double ParabolaVertex(double r_minus, double r_zero, double r_plus);

}  // namespace lookout
