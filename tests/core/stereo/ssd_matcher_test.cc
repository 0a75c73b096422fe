#include "core/stereo/ssd_matcher.h"

#include "core/util/check.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace lookout {
namespace {

// Focal length, baseline and ranges that make disparities 0..50 px searchable.
constexpr double kFocal = 1000.0, kBaseline = 10.0;

MatchOptions Options() {
  MatchOptions o;
  o.min_range_m = 200.0;    // 50 px
  o.max_range_m = 20000.0;  // 0.5 px
  o.min_row_support = 0;    // single points here; row support has its own test
  return o;
}

// Share of pixel u (spanning u - 0.5 .. u + 0.5) lit by a step at `a` blurred by a Gaussian
// lens spread of sigma: the integral of the normal CDF over the pixel.
double StepCover(int u, double a, double sigma) {
  const auto g = [](double t) {  // antiderivative of the normal CDF
    return t * 0.5 * std::erfc(-t / std::sqrt(2.0)) +
           std::exp(-0.5 * t * t) / std::sqrt(2.0 * M_PI);
  };
  return sigma * (g((u + 0.5 - a) / sigma) - g((u - 0.5 - a) / sigma));
}

// A dark box on a brightness gradient, striped, its left edge at `edge`, as a camera sees it
// (lens blur of 0.7 px, pixel-area integration), rows 20..59; the whole picture moves with it.
cv::Mat BoxImage(double edge, double width = 40.0) {
  cv::Mat image(80, 320, CV_8UC3);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const double cover = StepCover(u, edge, 0.7) - StepCover(u, edge + width, 0.7);
      const bool on_rows = v >= 20 && v < 60;
      const double sky = 190.0 + 0.1 * (u - edge);      // shifts with the box: a pure shift
      const double hull = 60.0 + 25.0 * ((v / 6) % 2);  // horizontal stripes on the hull
      const double value = on_rows ? cover * hull + (1.0 - cover) * sky : sky;
      image.at<cv::Vec3b>(v, u) =
          cv::Vec3b(cv::saturate_cast<uchar>(value * 1.05), cv::saturate_cast<uchar>(value),
                    cv::saturate_cast<uchar>(value * 0.9));
    }
  }
  return image;
}

std::vector<SalientPoint> PointsAt(double u, std::initializer_list<int> rows, int polarity) {
  std::vector<SalientPoint> points;
  for (int v : rows) points.push_back({static_cast<float>(u), v, polarity, 100.f, 100.f});
  return points;
}

TEST(ParabolaVertex, IsEq410) {
  // (R(-1) - R(1)) / (2R(-1) - 4R(0) + 2R(1)) = (4 - 2) / (8 - 4 + 4) = 0.25
  EXPECT_DOUBLE_EQ(ParabolaVertex(4.0, 1.0, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(ParabolaVertex(3.0, 1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(ParabolaVertex(1.0, 1.0, 1.0), 0.0);  // flat: no vertex
}

// Eq. (3-2) the plain way, for the vectorised sum to be checked against.
double BruteSsd(const cv::Mat& a, int ua, const cv::Mat& b, int ub, int v, int half) {
  double sum = 0.0;
  for (int dv = -half; dv <= half; ++dv) {
    for (int du = -half; du <= half; ++du) {
      const cv::Vec3b pa = a.at<cv::Vec3b>(v + dv, ua + du), pb = b.at<cv::Vec3b>(v + dv, ub + du);
      for (int c = 0; c < 3; ++c) sum += (double(pa[c]) - pb[c]) * (pa[c] - pb[c]);
    }
  }
  return sum;
}

TEST(MatchSalientPoints, SsdIsEq32ForEveryWindowSize) {
  // Random texture shifted by 17 px: every window size's best SSD is the brute-force minimum
  // over the disparities searched (the 128-bit path sums 16 bytes at a time plus a masked tail).
  cv::Mat left(60, 200, CV_8UC3), right;
  cv::RNG rng(5);
  rng.fill(left, cv::RNG::UNIFORM, 0, 240);  // below the saturation level of 250
  const cv::Mat noise = cv::Mat(left.size(), CV_8UC3);
  right = cv::Mat::zeros(left.size(), CV_8UC3);
  left.colRange(17, 200).copyTo(right.colRange(0, 183));
  rng.fill(noise, cv::RNG::UNIFORM, 0, 9);
  right += noise;  // so that minima are not zero
  for (int window = 3; window <= 31; window += 2) {
    MatchOptions o = Options();
    o.window_px = window;
    o.max_relative_ssd = 4.0;
    const int half = window / 2;
    const MatchResult r =
        MatchSalientPoints(left, right, PointsAt(120.0, {30}, +1), o, kFocal, kBaseline);
    ASSERT_EQ(r.matches.size(), 1u) << "window " << window;
    const cv::Range range = DisparityRange(o, kFocal, kBaseline);
    double best = 1e300;
    for (int d = std::max(range.start, 0); d < range.end; ++d)
      best = std::min(best, BruteSsd(left, 120, right, 120 - d, 30, half));
    EXPECT_EQ(r.matches[0].ssd, best) << "window " << window;
    EXPECT_NEAR(r.matches[0].disparity_px, 17.0, 0.05) << "window " << window;
  }
}

TEST(MatchSalientPoints, RejectsAWindowWhoseOnlyEdgeRunsAlongTheScanLine) {
  // The aperture problem: a window on a hull's top edge, away from its ends, looks the same at
  // every disparity that keeps it on the hull. Here the right hull is shaded a little (its
  // brightness falls towards its left end), so the SSD slides down a gentle valley to the
  // last disparity before the window meets the sky at the hull's end, where it jumps: steep
  // on one side only. The true disparity is 10; the valley's end is 19.
  const auto hull_image = [](int hull_start, double shade) {
    cv::Mat image(80, 320, CV_8UC3, cv::Scalar(200, 200, 200));  // sky
    for (int v = 40; v < 80; ++v) {
      for (int u = hull_start; u < 320; ++u) {
        image.at<cv::Vec3b>(v, u) =
            cv::Vec3b::all(cv::saturate_cast<uchar>(60 + shade * (u - hull_start)));
      }
    }
    return image;
  };
  const cv::Mat left = hull_image(100, 0.0), right = hull_image(90, 0.5);
  const MatchResult r =
      MatchSalientPoints(left, right, PointsAt(112.0, {40}, -1), Options(), kFocal, kBaseline);
  EXPECT_TRUE(r.matches.empty()) << "matched at disparity " << r.matches[0].disparity_px;
  EXPECT_EQ(r.stats.flat, 1);
}

TEST(MatchPlanned, PlansOnTheLeftImageAloneAndMatchesAsOneStep) {
  const cv::Mat left = BoxImage(100.3), right = BoxImage(88.0);
  std::vector<SalientPoint> points =
      PointsAt(100.0, {1, 30, 40, 50}, -1);  // row 1: window off the image
  points.push_back({140.0f, 40, +1, 100.f, 100.f});
  points.push_back({318.0f, 40, +1, 100.f, 100.f});  // at the right edge
  const MatchOptions o = Options();
  const std::vector<PointSearch> plans = PlanSearches(left, points, o, kFocal, kBaseline);
  ASSERT_EQ(plans.size(), points.size());
  EXPECT_EQ(plans[0].decision, SearchDecision::kNearBorder);
  EXPECT_EQ(plans[1].decision, SearchDecision::kSearch);
  EXPECT_EQ(plans[5].decision, SearchDecision::kNearBorder);
  // Right rows no searched point reads may hold anything.
  cv::Mat scrambled = right.clone();
  scrambled.rowRange(0, 20).setTo(cv::Scalar(0, 255, 0));
  scrambled.rowRange(60, 80).setTo(cv::Scalar(255, 0, 255));
  const MatchResult planned = MatchPlanned(left, scrambled, points, plans, o);
  const MatchResult direct = MatchSalientPoints(left, right, points, o, kFocal, kBaseline);
  ASSERT_EQ(planned.matches.size(), direct.matches.size());
  ASSERT_FALSE(direct.matches.empty());
  for (size_t i = 0; i < direct.matches.size(); ++i) {
    EXPECT_EQ(planned.matches[i].disparity_px, direct.matches[i].disparity_px);
    EXPECT_EQ(planned.matches[i].v, direct.matches[i].v);
  }
  EXPECT_EQ(planned.stats.near_border, direct.stats.near_border);
  EXPECT_EQ(planned.stats.candidates, static_cast<int>(points.size()));
}

TEST(DisparityRange, FollowsTheRangeLimits) {
  const cv::Range r = DisparityRange(Options(), kFocal, kBaseline);
  EXPECT_EQ(r.start, -1);  // floor(0.5) - 1
  EXPECT_EQ(r.end, 52);    // ceil(50) + 2, exclusive
}

TEST(MatchSalientPoints, RecoversASubPixelShiftOfAnEdge) {
  // Eq. (4-10)'s parabola is asserted; the gradient refinement is reported (it helps on the
  // simulator's ships, not on this clean edge).
  double worst = 0.0, worst_whole = 0.0, worst_refined = 0.0;
  for (double truth : {12.0, 12.13, 12.25, 12.5, 12.71, 12.9, 23.37}) {
    const cv::Mat left = BoxImage(150.3), right = BoxImage(150.3 - truth);
    for (SubpixelMethod method :
         {SubpixelMethod::kNone, SubpixelMethod::kParabola, SubpixelMethod::kParabolaGradient}) {
      MatchOptions options = Options();
      options.subpixel = method;
      const MatchResult r = MatchSalientPoints(left, right, PointsAt(150.0, {30, 40, 50}, -1),
                                               options, kFocal, kBaseline);
      ASSERT_EQ(r.matches.size(), 3u) << "truth " << truth;
      double& w = method == SubpixelMethod::kParabola ? worst
                  : method == SubpixelMethod::kNone   ? worst_whole
                                                      : worst_refined;
      for (const StereoMatch& m : r.matches) w = std::max(w, std::abs(m.disparity_px - truth));
    }
  }
  std::printf("edge shift: worst error %.4f px parabola, %.4f refined, %.4f whole-pixel\n", worst,
              worst_refined, worst_whole);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(worst_refined, 0.03);
  EXPECT_GT(worst_whole, 0.3);  // the case the parabola is there for
}

// Sea in sun glitter at 185 grey, a third of it sparkles clipped to white, different in each
// view (glitter is specular: 8-20 m apart the cameras see different glints); rows 20..59 hold
// a dark striped hull from `edge` to `edge + width`, blurred and pixel-integrated as in BoxImage.
cv::Mat GlitterHullImage(double edge, double width, unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat image(80, 320, CV_8UC3);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const double sea = rng.uniform(0.0, 1.0) < 0.33 ? 255.0 : 185.0;
      const double cover =
          v >= 20 && v < 60 ? StepCover(u, edge, 0.7) - StepCover(u, edge + width, 0.7) : 0.0;
      const double hull = 55.0 + 20.0 * ((v / 6) % 2);
      image.at<cv::Vec3b>(v, u) =
          cv::Vec3b::all(cv::saturate_cast<uchar>(cover * hull + (1.0 - cover) * sea));
    }
  }
  return image;
}

TEST(MatchSalientPoints, MatchesAHullAgainstGlitterThatDiffersBetweenTheViews) {
  const double truth = 14.3;
  const cv::Mat left = GlitterHullImage(150.4, 30.0, 1),
                right = GlitterHullImage(150.4 - truth, 30.0, 2);
  std::vector<SalientPoint> hull = PointsAt(150.0, {24, 28, 32, 36, 40, 44, 48, 52, 56}, -1);
  const std::vector<SalientPoint> far_edge =
      PointsAt(180.0, {24, 28, 32, 36, 40, 44, 48, 52, 56}, +1);
  hull.insert(hull.end(), far_edge.begin(), far_edge.end());
  MatchOptions options = Options();
  options.glare_min_dark_share = 1.0;  // the plain SSD: every template is too saturated
  const MatchResult plain = MatchSalientPoints(left, right, hull, options, kFocal, kBaseline);
  EXPECT_TRUE(plain.matches.empty());
  EXPECT_GE(plain.stats.saturated, static_cast<int>(hull.size()) - 1);

  const MatchResult glare = MatchSalientPoints(left, right, hull, Options(), kFocal, kBaseline);
  // Where a glint lies behind an edge pixel in one view only, that pixel's grey differs
  // between the views: some edge windows stay dissimilar. Two in three must match.
  EXPECT_GE(glare.matches.size(), hull.size() * 2 / 3);
  EXPECT_EQ(glare.stats.glare, static_cast<int>(glare.matches.size()));
  double sum_sq = 0.0;
  for (const StereoMatch& m : glare.matches) {
    EXPECT_NEAR(m.disparity_px, truth, 0.5) << "row " << m.v << " column " << m.u;
    sum_sq += (m.disparity_px - truth) * (m.disparity_px - truth);
  }
  const double rms = std::sqrt(sum_sq / std::max<size_t>(1, glare.matches.size()));
  std::printf("hull in glitter: %zu of %zu points, disparity RMS %.3f px\n", glare.matches.size(),
              hull.size(), rms);
  EXPECT_LT(rms, 0.25);

  // The glitter alone, above the hull, has nothing dark: its templates stay rejected.
  const MatchResult sea = MatchSalientPoints(left, right, PointsAt(165.0, {4, 8, 12, 16}, +1),
                                             Options(), kFocal, kBaseline);
  EXPECT_TRUE(sea.matches.empty());
  EXPECT_EQ(sea.stats.saturated, 4);
}

TEST(MatchSalientPoints, ReverseCheckRejectsARepeatedTextureFalseMatch) {
  // The left image holds the hull twice (at 100 and, 4 levels lighter, at 130); the right holds
  // it once, at 90. From the copy the best right window is that hull (d = 40), but searching
  // back from it along the left scan line lands on the true hull at 100 (d = 10).
  cv::Mat left = BoxImage(100.0, 20.0);
  const cv::Mat copy = BoxImage(130.0, 20.0);
  for (int v = 20; v < 60; ++v) {
    for (int u = 128; u < 160; ++u)
      left.at<cv::Vec3b>(v, u) = copy.at<cv::Vec3b>(v, u) + cv::Vec3b::all(4);
  }
  const cv::Mat right = BoxImage(90.0, 20.0);  // the true hull, disparity 10
  MatchOptions options = Options();
  const MatchResult true_edge =
      MatchSalientPoints(left, right, PointsAt(100.0, {40}, -1), options, kFocal, kBaseline);
  ASSERT_EQ(true_edge.matches.size(), 1u);
  EXPECT_NEAR(true_edge.matches[0].disparity_px, 10.0, 0.05);
  const MatchResult copy_edge =
      MatchSalientPoints(left, right, PointsAt(130.0, {40}, -1), options, kFocal, kBaseline);
  EXPECT_TRUE(copy_edge.matches.empty());
  EXPECT_EQ(copy_edge.stats.reverse_failed, 1);
}

TEST(MatchSalientPoints, RejectsPeriodicTextureAsAmbiguous) {
  cv::Mat left(60, 320, CV_8UC3), right(60, 320, CV_8UC3);
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 320; ++u) {
      // Stripes with a 16 px period: every 16 px of disparity fits as well.
      const uchar l = (u / 8) % 2 ? 200 : 60, r = ((u + 10) / 8) % 2 ? 200 : 60;
      left.at<cv::Vec3b>(v, u) = cv::Vec3b::all(l);
      right.at<cv::Vec3b>(v, u) = cv::Vec3b::all(r);
    }
  }
  const MatchResult r =
      MatchSalientPoints(left, right, PointsAt(160.0, {30}, +1), Options(), kFocal, kBaseline);
  EXPECT_TRUE(r.matches.empty());
  EXPECT_EQ(r.stats.ambiguous, 1);
}

TEST(MatchSalientPoints, RowSupportKeepsEdgesAndDropsLoners) {
  const cv::Mat left = BoxImage(150.3), right = BoxImage(140.3);
  MatchOptions options = Options();
  options.min_row_support = 2;
  // Five rows of one edge support each other; a lone point on the hull's other edge does not.
  std::vector<SalientPoint> points = PointsAt(150.0, {36, 37, 38, 39, 40}, -1);
  points.push_back({190.0f, 50, +1, 100.f, 100.f});
  const MatchResult r = MatchSalientPoints(left, right, points, options, kFocal, kBaseline);
  EXPECT_EQ(r.matches.size(), 5u);
  EXPECT_EQ(r.stats.unsupported, 1);
  EXPECT_EQ(r.stats.accepted, 5);
}

TEST(MatchSalientPoints, RejectsFlatRegionsAndBorders) {
  const cv::Mat flat(60, 320, CV_8UC3, cv::Scalar::all(128));
  const MatchResult r =
      MatchSalientPoints(flat, flat, PointsAt(160.0, {30}, +1), Options(), kFocal, kBaseline);
  EXPECT_EQ(r.stats.flat, 1);
  // So near the left edge that no disparity keeps its window inside the right image.
  const MatchResult edge =
      MatchSalientPoints(flat, flat, PointsAt(5.0, {30}, +1), Options(), kFocal, kBaseline);
  EXPECT_EQ(edge.stats.near_border, 1);
}

TEST(MatchOptions, CheckNamesEachField) {
  const auto message = [](MatchOptions o) {
    try {
      o.Check();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  MatchOptions o;
  o.window_px = 8;
  EXPECT_NE(message(o).find("match.window_px"), std::string::npos);
  o = MatchOptions();
  o.min_range_m = 30000.0;
  EXPECT_NE(message(o).find("match.min_range_m"), std::string::npos);
  o = MatchOptions();
  o.ambiguity_ratio = 1.5;
  EXPECT_NE(message(o).find("match.ambiguity_ratio"), std::string::npos);
  o = MatchOptions();
  o.reverse_tolerance_px = -1;
  EXPECT_NE(message(o).find("match.reverse_tolerance_px"), std::string::npos);
  o = MatchOptions();
  o.min_row_support = 9;
  EXPECT_NE(message(o).find("match.min_row_support"), std::string::npos);
  o = MatchOptions();
  o.max_relative_ssd = 0;
  EXPECT_NE(message(o).find("match.max_relative_ssd"), std::string::npos);
  o = MatchOptions();
  o.max_saturated_share = 2;
  EXPECT_NE(message(o).find("match.max_saturated_share"), std::string::npos);
  o = MatchOptions();
  o.glare_min_dark_share = -0.1;
  EXPECT_NE(message(o).find("match.glare_min_dark_share"), std::string::npos);
  o = MatchOptions();
  o.min_curvature = std::nan("");
  EXPECT_NE(message(o).find("match.min_curvature"), std::string::npos);
}

}  // namespace
}  // namespace lookout
