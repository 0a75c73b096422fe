#include "core/stereo/ssd_matcher.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>

namespace lookout {

void MatchOptions::Check() const {
  LOOKOUT_CHECK(window_px >= 3 && window_px <= 31 && window_px % 2 == 1)
      << "match.window_px must be odd and in [3, 31], got " << window_px;
  LOOKOUT_CHECK(min_range_m > 0.0 && min_range_m < max_range_m)
      << "match.min_range_m must be positive and below match.max_range_m, got " << min_range_m
      << " and " << max_range_m;
  LOOKOUT_CHECK(std::isfinite(max_range_m)) << "match.max_range_m must be finite";
  LOOKOUT_CHECK(reverse_tolerance_px >= 0.0 && reverse_tolerance_px <= 5.0)
      << "match.reverse_tolerance_px must be in [0, 5], got " << reverse_tolerance_px;
  LOOKOUT_CHECK(ambiguity_ratio > 0.0 && ambiguity_ratio <= 1.0)
      << "match.ambiguity_ratio must be in (0, 1], got " << ambiguity_ratio;
  LOOKOUT_CHECK(min_curvature >= 0.0 && std::isfinite(min_curvature))
      << "match.min_curvature must be >= 0, got " << min_curvature;
  LOOKOUT_CHECK(max_relative_ssd > 0.0 && max_relative_ssd <= 4.0)
      << "match.max_relative_ssd must be in (0, 4], got " << max_relative_ssd;
  LOOKOUT_CHECK(min_row_support >= 0 && min_row_support <= 8)
      << "match.min_row_support must be in [0, 8], got " << min_row_support;
  LOOKOUT_CHECK(max_saturated_share >= 0.0 && max_saturated_share <= 1.0)
      << "match.max_saturated_share must be in [0, 1], got " << max_saturated_share;
  LOOKOUT_CHECK(glare_min_dark_share >= 0.0 && glare_min_dark_share <= 1.0)
      << "match.glare_min_dark_share must be in [0, 1], got " << glare_min_dark_share;
}

cv::Range DisparityRange(const MatchOptions& options, double focal_px, double baseline_m) {
  const double d_far = focal_px * baseline_m / options.max_range_m;
  const double d_near = focal_px * baseline_m / options.min_range_m;
  // One pixel of slack on each side so the parabola has neighbours at the limits (the end is
  // exclusive).
  return cv::Range(static_cast<int>(std::floor(d_far)) - 1,
                   static_cast<int>(std::ceil(d_near)) + 2);
}

double ParabolaVertex(double r_minus, double r_zero, double r_plus) {
  const double denom = 2.0 * r_minus - 4.0 * r_zero + 2.0 * r_plus;
  if (denom <= 0.0) return 0.0;
  return (r_minus - r_plus) / denom;  // Eq. (4-10)
}

namespace {

// Sum of (a[k] - b[k])^2 over n bytes. With 128-bit intrinsics (SSE2, NEON) 16 bytes at a
// time; a tail shorter than 16 reloads the last 16 bytes with the lanes already summed masked
// out, so nothing outside [0, n) is read. Exact integers, as the scalar loop.
inline int SquaredDifferenceSum(const uchar* a, const uchar* b, int n) {
  int k = 0, sum = 0;
#if CV_SIMD128
  if (n >= 16) {
    const auto squares = [](const cv::v_uint8x16& x, const cv::v_uint8x16& y) {
      cv::v_uint16x8 x0, x1, y0, y1;
      cv::v_expand(x, x0, x1);
      cv::v_expand(y, y0, y1);
      const cv::v_int16x8 d0 = cv::v_reinterpret_as_s16(x0) - cv::v_reinterpret_as_s16(y0);
      const cv::v_int16x8 d1 = cv::v_reinterpret_as_s16(x1) - cv::v_reinterpret_as_s16(y1);
      return cv::v_dotprod(d0, d0) + cv::v_dotprod(d1, d1);
    };
    cv::v_int32x4 acc = cv::v_setzero_s32();
    for (; k + 16 <= n; k += 16) acc += squares(cv::v_load(a + k), cv::v_load(b + k));
    if (k < n) {
      // Lane i of the last 16 bytes is new when i >= 16 - (n - k).
      alignas(16) static const uchar kMask[32] = {
          0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,   0,
          255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};
      const cv::v_uint8x16 mask = cv::v_load(kMask + (n - k));
      acc += squares(cv::v_load(a + n - 16) & mask, cv::v_load(b + n - 16) & mask);
      k = n;
    }
    sum = cv::v_reduce_sum(acc);
  }
#endif
  for (; k < n; ++k) {
    const int d = int(a[k]) - int(b[k]);
    sum += d * d;
  }
  return sum;
}

// Eq. (3-2): SSD over B, G, R between the window at (ua, v) in a and at (ub, v) in b.
float Ssd(const cv::Mat& a, int ua, const cv::Mat& b, int ub, int v, int half) {
  int sum = 0;
  const int n = 3 * (2 * half + 1);
  for (int dv = -half; dv <= half; ++dv) {
    sum += SquaredDifferenceSum(a.ptr<uchar>(v + dv) + 3 * (ua - half),
                                b.ptr<uchar>(v + dv) + 3 * (ub - half), n);
  }
  return static_cast<float>(sum);
}

// Sum of squared deviations from the mean, per channel, over the window at (u, v).
float WindowEnergy(const cv::Mat& image, int u, int v, int half) {
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
  const int n = 2 * half + 1;
  for (int dv = -half; dv <= half; ++dv) {
    const uchar* p = image.ptr<uchar>(v + dv) + 3 * (u - half);
    for (int k = 0; k < n; ++k) {
      for (int c = 0; c < 3; ++c) {
        sum[c] += p[3 * k + c];
        sq[c] += double(p[3 * k + c]) * p[3 * k + c];
      }
    }
  }
  const double count = double(n) * n;
  return static_cast<float>(sq[0] + sq[1] + sq[2] -
                            (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) / count);
}

constexpr int kClipLevel = 250;             // a channel at or above this is clipped by the sensor
constexpr int kDarkLevel = kClipLevel / 2;  // no channel above this: dark (a hull, not lit sea)

inline int Brightest(const uchar* bgr) { return std::max({bgr[0], bgr[1], bgr[2]}); }
inline float Brightest(const float (&bgr)[3]) { return std::max({bgr[0], bgr[1], bgr[2]}); }

// Shares of the window's pixels that are clipped and that are dark.
struct Exposure {
  float clipped = 0.0f, dark = 0.0f;
};
Exposure WindowExposure(const cv::Mat& image, int u, int v, int half) {
  int clipped = 0, dark = 0;
  const int n = 2 * half + 1;
  for (int dv = -half; dv <= half; ++dv) {
    const uchar* p = image.ptr<uchar>(v + dv) + 3 * (u - half);
    for (int k = 0; k < 3 * n; k += 3) {
      const int brightest = Brightest(p + k);
      clipped += brightest >= kClipLevel;
      dark += brightest <= kDarkLevel;
    }
  }
  const float pixels = static_cast<float>(n * n);
  return {clipped / pixels, dark / pixels};
}

// A pixel clipped in one view and lit, but not clipped, in the other (brightest channels).
template <typename T>
bool OneViewSparkle(T a, T b) {
  return (a >= kClipLevel) != (b >= kClipLevel) && std::min(a, b) > kDarkLevel;
}

// Eq. (3-2) for a template in sun glitter (beyond the dissertation). Glitter is specular: a
// sparkle one camera sees is often missing for the other, 8-20 m away. A pixel clipped in one
// view only says the sea was bright there, so it contradicts the other view only where that
// one is dark (a hull); pairs of a clipped and a lit pixel are left out. The sum is scaled to
// the whole window so that shifts leaving out different numbers of pairs compare.
float GlareSsd(const cv::Mat& a, int ua, const cv::Mat& b, int ub, int v, int half) {
  int sum = 0, used = 0;
  const int n = 2 * half + 1;
  for (int dv = -half; dv <= half; ++dv) {
    const uchar* p = a.ptr<uchar>(v + dv) + 3 * (ua - half);
    const uchar* q = b.ptr<uchar>(v + dv) + 3 * (ub - half);
    for (int k = 0; k < 3 * n; k += 3) {
      if (OneViewSparkle(Brightest(p + k), Brightest(q + k))) continue;
      ++used;
      for (int c = 0; c < 3; ++c) {
        const int d = int(p[k + c]) - int(q[k + c]);
        sum += d * d;
      }
    }
  }
  const int pixels = n * n;
  // Under a quarter of the window left: nothing to compare; the worst cost there is.
  if (4 * used < pixels) return 3.0f * pixels * 255.0f * 255.0f;
  return static_cast<float>(sum) * static_cast<float>(pixels) / static_cast<float>(used);
}

struct Curve {
  std::vector<float> cost;   // cost[i] for disparity range.start + i
  int best = -1;             // index of the minimum (see SelectMinimum)
  float best_cost = 0.0f;    // its SSD at the sub-pixel vertex (see SelectMinimum)
  float second_cost = 0.0f;  // the next local minimum's, at least two steps away (inf: none)
};

// The SSD at the vertex of the parabola through cost[i] and its neighbours (Eq. 4-9): what
// the minimum would cost at its sub-pixel place.
float VertexCost(const std::vector<float>& cost, int i) {
  if (i == 0 || i + 1 == static_cast<int>(cost.size())) return cost[i];
  const float curvature = cost[i - 1] - 2.0f * cost[i] + cost[i + 1];
  if (curvature <= 0.0f) return cost[i];
  const float slope = 0.5f * (cost[i + 1] - cost[i - 1]);
  return std::max(0.0f, cost[i] - slope * slope / (2.0f * curvature));
}

// SSD along the scan line: template at (u, v) in `ref`, candidates at u + sign * d in `other`;
// the glare cost when `glare`.
void ScanLine(const cv::Mat& ref, const cv::Mat& other, int u, int v, int sign,
              const cv::Range& range, int half, bool glare, Curve* curve) {
  curve->cost.resize(range.size());
  for (int i = 0; i < range.size(); ++i) {
    const int w = u + sign * (range.start + i);
    curve->cost[i] = glare ? GlareSsd(ref, u, other, w, v, half) : Ssd(ref, u, other, w, v, half);
  }
}

// The minimum of the curve and the next best, compared at their sub-pixel vertices. A sharp
// edge half a pixel off the whole-pixel grid costs several times more at the grid than at its
// place, so whole-pixel SSDs would favour whichever of two alike places (repeated structure:
// a ship's masts and containers) happens to fall on the grid, and see no ambiguity. Not for
// the glare cost (`at_vertices` false): pairs it leaves out make its curve jump from one
// disparity to the next, and a parabola through a jump can reach zero anywhere.
void SelectMinimum(Curve* c, bool at_vertices) {
  const std::vector<float>& cost = c->cost;
  const int n = static_cast<int>(cost.size());
  const auto local = [&](int i) {
    return (i == 0 || cost[i] <= cost[i - 1]) && (i == n - 1 || cost[i] <= cost[i + 1]);
  };
  c->best = 0;
  c->best_cost = c->second_cost = std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i) {
    if (!local(i)) continue;
    const float value = at_vertices ? VertexCost(cost, i) : cost[i];
    if (value < c->best_cost) {
      c->best = i;
      c->best_cost = value;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (local(i) && std::abs(i - c->best) >= 2) {
      c->second_cost = std::min(c->second_cost, at_vertices ? VertexCost(cost, i) : cost[i]);
    }
  }
}

// Keys' cubic convolution (a = -0.5) at fraction t past a pixel: the weights of the pixels
// at offsets -1, 0, 1, 2.
struct CubicWeights {
  float w[4];
  explicit CubicWeights(float t) {
    const float t2 = t * t, t3 = t2 * t;
    w[0] = -0.5f * t3 + t2 - 0.5f * t;
    w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
    w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
    w[3] = 0.5f * t3 - 0.5f * t2;
  }
};

// Samples a BGR row at x0 + t + k for k = 0 .. count - 1 (all at one fraction t), into
// out[k][c].
void SampleRow(const uchar* row, int x0, const CubicWeights& cubic, int count, float (*out)[3]) {
  for (int k = 0; k < count; ++k) {
    const uchar* p = row + 3 * (x0 + k - 1);
    for (int c = 0; c < 3; ++c) {
      out[k][c] =
          cubic.w[0] * p[c] + cubic.w[1] * p[3 + c] + cubic.w[2] * p[6 + c] + cubic.w[3] * p[9 + c];
    }
  }
}

// Gauss-Newton on s for sum (L(x - s/2) - R(x - d + s/2))^2. Shifting both windows half-way
// gives both the same interpolation blur (the idea of Shimizu and Okutomi's bias cancellation).
// Every sample of a window row shares one fraction, so each row is sampled once per
// iteration, one pixel wider on each side for the central-difference gradients. With `glare`
// the pairs GlareSsd leaves out are left out here too.
double RefineShift(const cv::Mat& left, const cv::Mat& right, int u, int v, int d, int half,
                   bool glare, double s) {
  const int n = 2 * half + 1;
  float l[33][3], r[33][3];  // window_px <= 31, plus one each side
  for (int iteration = 0; iteration < 8; ++iteration) {
    double jtj = 0.0, jte = 0.0;
    const float h = static_cast<float>(0.5 * s);
    // Sample k of a row is at column u - half - 1 + k - h on the left, that - d + 2h on the right.
    const float xl = static_cast<float>(u - half - 1) - h,
                xr = static_cast<float>(u - half - 1 - d) + h;
    const int il = static_cast<int>(std::floor(xl)), ir = static_cast<int>(std::floor(xr));
    const CubicWeights wl(xl - static_cast<float>(il)), wr(xr - static_cast<float>(ir));
    for (int dv = -half; dv <= half; ++dv) {
      SampleRow(left.ptr<uchar>(v + dv), il, wl, n + 2, l);
      SampleRow(right.ptr<uchar>(v + dv), ir, wr, n + 2, r);
      for (int k = 1; k <= n; ++k) {
        if (glare && OneViewSparkle(Brightest(l[k]), Brightest(r[k]))) continue;
        for (int c = 0; c < 3; ++c) {
          const float gl = 0.5f * (l[k + 1][c] - l[k - 1][c]);
          const float gr = 0.5f * (r[k + 1][c] - r[k - 1][c]);
          const float e = l[k][c] - r[k][c];
          const float j = -0.5f * (gl + gr);  // de/ds
          jtj += double(j) * j;
          jte += double(j) * e;
        }
      }
    }
    if (jtj <= 1e-9) break;
    const double step = std::clamp(-jte / jtj, -0.5, 0.5);
    s = std::clamp(s + step, -1.0, 1.0);
    if (std::abs(step) < 1e-4) break;
  }
  return s;
}

// Drops matches without enough like them on the rows around (see MatchOptions).
void RequireRowSupport(int min_support, MatchResult* result) {
  if (min_support <= 0) return;
  std::vector<StereoMatch>& m = result->matches;
  // Matches arrive row by row (salient points are scanned in row order); sort to be sure.
  std::sort(m.begin(), m.end(), [](const StereoMatch& a, const StereoMatch& b) {
    return a.v != b.v ? a.v < b.v : a.u < b.u;
  });
  std::vector<char> keep(m.size(), 0);
  size_t lo = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    while (m[lo].v < m[i].v - 2) ++lo;
    int support = 0;
    for (size_t j = lo; j < m.size() && m[j].v <= m[i].v + 2; ++j) {
      if (j == i || m[j].v == m[i].v) continue;
      if (std::abs(m[j].u - m[i].u) <= 2 &&
          std::abs(m[j].disparity_px - m[i].disparity_px) <= 0.5f) {
        ++support;
      }
    }
    keep[i] = support >= min_support;
  }
  size_t out = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    if (keep[i]) m[out++] = m[i];
  }
  result->stats.unsupported = static_cast<int>(m.size() - out);
  result->stats.accepted -= result->stats.unsupported;
  m.resize(out);
}

// The window's sizes, as every point's search uses them.
struct MatchSetup {
  int half = 0;                // half the window side
  double window_pixels = 0.0;  // pixels times channels
  explicit MatchSetup(const MatchOptions& options)
      : half(options.window_px / 2), window_pixels(3.0 * options.window_px * options.window_px) {}
};

// Scratch of one thread: the SSD curves along the line and back.
struct MatchScratch {
  Curve forward, reverse;
};

// The window and its right candidates, with this many pixels for interpolation, stay inside
// the images.
constexpr int kPad = 4;

// What is decided about a salient point before the right image is read.
PointSearch PlanPoint(const cv::Mat& left, const SalientPoint& p, const float* lowest_disparity,
                      const cv::Range& full_range, const MatchOptions& options,
                      const MatchSetup& setup) {
  const int half = setup.half;
  PointSearch plan;
  cv::Range& range = plan.disparities;
  range = full_range;
  if (lowest_disparity) {
    // One pixel below the bound so the parabola has a neighbour there.
    range.start = std::max(range.start, static_cast<int>(std::floor(*lowest_disparity)) - 1);
    if (range.size() < 3) {
      plan.decision = SearchDecision::kNothingToSearch;
      return plan;
    }
  }
  const int u = plan.u = static_cast<int>(std::lround(p.u));
  const int v = p.v;
  // Larger disparities would put the point outside the right image, where it cannot be matched.
  range.end = std::min(range.end, u - half - kPad + 1);
  if (v - half < 0 || v + half >= left.rows || u - half < 0 || u + half >= left.cols ||
      range.size() < 3 || u - range.start + half + kPad >= left.cols) {
    plan.decision = SearchDecision::kNearBorder;
    return plan;
  }
  const Exposure exposure = WindowExposure(left, u, v, half);
  const bool saturated = exposure.clipped > options.max_saturated_share;
  plan.glare = saturated && exposure.dark >= options.glare_min_dark_share;
  plan.decision = saturated && !plan.glare ? SearchDecision::kSaturated : SearchDecision::kSearch;
  return plan;
}

// Matches one salient point (Eq. 3-2, Fig. 3-7, Eq. 4-9/4-10); counts a rejection's reason in
// `stats`, or returns the match.
std::optional<StereoMatch> MatchPoint(const cv::Mat& left, const cv::Mat& right,
                                      const SalientPoint& p, const PointSearch& plan,
                                      const MatchOptions& options, const MatchSetup& setup,
                                      MatchScratch* scratch, MatchStats* stats) {
  const int half = setup.half;
  const double window_pixels = setup.window_pixels;
  Curve& forward = scratch->forward;
  Curve& reverse = scratch->reverse;
  const cv::Range range = plan.disparities;
  const int u = plan.u, v = p.v;
  switch (plan.decision) {
    case SearchDecision::kSearch:
      break;
    case SearchDecision::kNothingToSearch:
      ++stats->nothing_to_search;
      return std::nullopt;
    case SearchDecision::kNearBorder:
      ++stats->near_border;
      return std::nullopt;
    case SearchDecision::kSaturated:
      ++stats->saturated;
      return std::nullopt;
  }
  ScanLine(left, right, u, v, -1, range, half, plan.glare, &forward);
  SelectMinimum(&forward, !plan.glare);
  const int best = forward.best;
  const int n = static_cast<int>(forward.cost.size());
  const auto [lowest, highest] = std::minmax_element(forward.cost.begin(), forward.cost.end());
  if (*highest - *lowest < options.min_curvature * window_pixels) {
    ++stats->flat;  // nothing along the line stands out
    return std::nullopt;
  }
  if (best == 0 || best == n - 1) {
    ++stats->at_range_limit;
    return std::nullopt;
  }
  // Eq. (4-9)'s R(s) looks at right column u - d + s: s = -1 is disparity d + 1.
  const float r0 = forward.cost[best], rm = forward.cost[best + 1], rp = forward.cost[best - 1];
  if (rm + rp - 2.0f * r0 < options.min_curvature * window_pixels) {
    ++stats->flat;
    return std::nullopt;
  }
  // A valley flat on one side (a window whose only edge runs along the scan line: the
  // aperture problem) can still curve steeply on the other. Two steps out, the SSD must
  // rise on both sides; a true match half a pixel off the grid does, a valley does not.
  const float rise = static_cast<float>(options.min_curvature * window_pixels);
  if ((best >= 2 && forward.cost[best - 2] - r0 < rise) ||
      (best + 2 < n && forward.cost[best + 2] - r0 < rise)) {
    ++stats->flat;
    return std::nullopt;
  }
  // A glare template's edges, clipped against dark, are the sharpest there are: half a pixel
  // off the grid they cost many times more than at their place, so compare at the vertex.
  const float best_ssd = plan.glare ? VertexCost(forward.cost, best) : r0;
  if (best_ssd > options.max_relative_ssd * WindowEnergy(left, u, v, half)) {
    ++stats->dissimilar;
    return std::nullopt;
  }
  // A second minimum nearly as deep: repeated texture. The floor of one grey level squared
  // per pixel keeps two perfect (zero) minima ambiguous too.
  // The glare cost knows less (it leaves pairs out, and sunlit white paint clips like glints
  // do): its rival must be four times worse, not twice.
  const double floor = window_pixels;
  const double ratio =
      plan.glare ? options.ambiguity_ratio * options.ambiguity_ratio : options.ambiguity_ratio;
  if (forward.best_cost + floor > ratio * (forward.second_cost + floor)) {
    ++stats->ambiguous;
    return std::nullopt;
  }
  const int d = range.start + best;
  // Fig. 3-7: the right window searched back along the left scan line must land on u.
  const int u_right = u - d;
  // Back along the left line, as far as the left image reaches.
  cv::Range back = range;
  back.end = std::min(back.end, left.cols - kPad - half - u_right);
  if (back.size() < 3 || back.end <= d) {
    ++stats->near_border;
    return std::nullopt;
  }
  ScanLine(right, left, u_right, v, +1, back, half, plan.glare, &reverse);
  SelectMinimum(&reverse, !plan.glare);
  if (std::abs(back.start + reverse.best - d) > options.reverse_tolerance_px) {
    ++stats->reverse_failed;
    return std::nullopt;
  }
  // The minimum of R(s) at s* puts the match at right column u - d + s*: disparity d - s*.
  double s = 0.0;
  if (options.subpixel != SubpixelMethod::kNone) s = ParabolaVertex(rm, r0, rp);  // Eq. (4-10)
  if (options.subpixel == SubpixelMethod::kParabolaGradient) {
    s = RefineShift(left, right, u, v, d, half, plan.glare, s);
  }
  ++stats->accepted;
  stats->glare += plan.glare;
  return StereoMatch{u, v, static_cast<float>(d - s), p.polarity, r0, plan.glare};
}

void Add(const MatchStats& part, MatchStats* total) {
  total->candidates += part.candidates;
  total->accepted += part.accepted;
  total->glare += part.glare;
  total->near_border += part.near_border;
  total->nothing_to_search += part.nothing_to_search;
  total->at_range_limit += part.at_range_limit;
  total->flat += part.flat;
  total->ambiguous += part.ambiguous;
  total->dissimilar += part.dissimilar;
  total->saturated += part.saturated;
  total->unsupported += part.unsupported;
  total->reverse_failed += part.reverse_failed;
}

}  // namespace

std::vector<PointSearch> PlanSearches(const cv::Mat& left, const std::vector<SalientPoint>& points,
                                      const MatchOptions& options, double focal_px,
                                      double baseline_m,
                                      const std::vector<float>* lowest_disparity) {
  options.Check();
  LOOKOUT_CHECK(left.type() == CV_8UC3) << "matching needs 8-bit BGR images";
  LOOKOUT_CHECK(!lowest_disparity || lowest_disparity->size() == points.size())
      << "one lowest disparity per salient point expected";
  const cv::Range full_range = DisparityRange(options, focal_px, baseline_m);
  const MatchSetup setup(options);
  std::vector<PointSearch> plans(points.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(points.size())), [&](const cv::Range& part) {
    for (int k = part.start; k < part.end; ++k) {
      plans[k] = PlanPoint(left, points[k], lowest_disparity ? &(*lowest_disparity)[k] : nullptr,
                           full_range, options, setup);
    }
  });
  return plans;
}

MatchResult MatchSalientPoints(const cv::Mat& left, const cv::Mat& right,
                               const std::vector<SalientPoint>& points, const MatchOptions& options,
                               double focal_px, double baseline_m,
                               const std::vector<float>* lowest_disparity) {
  return MatchPlanned(left, right, points,
                      PlanSearches(left, points, options, focal_px, baseline_m, lowest_disparity),
                      options);
}

MatchResult MatchPlanned(const cv::Mat& left, const cv::Mat& right,
                         const std::vector<SalientPoint>& points,
                         const std::vector<PointSearch>& plans, const MatchOptions& options) {
  options.Check();
  LOOKOUT_CHECK(left.type() == CV_8UC3 && right.type() == CV_8UC3 && left.size() == right.size())
      << "matching needs two 8-bit BGR images of one size";
  LOOKOUT_CHECK(plans.size() == points.size()) << "one search plan per salient point expected";
  const MatchSetup setup(options);
  // Points are independent: match blocks of them in parallel, each block into its own list,
  // joined in the points' order so that the result does not depend on the thread count.
  constexpr int kBlock = 256;
  const int blocks = static_cast<int>((points.size() + kBlock - 1) / kBlock);
  std::vector<MatchResult> parts(blocks);
  cv::parallel_for_(cv::Range(0, blocks), [&](const cv::Range& range) {
    MatchScratch scratch;
    for (int block = range.start; block < range.end; ++block) {
      MatchResult& part = parts[block];
      const size_t end = std::min(points.size(), size_t(block + 1) * kBlock);
      for (size_t k = size_t(block) * kBlock; k < end; ++k) {
        ++part.stats.candidates;
        const std::optional<StereoMatch> m =
            MatchPoint(left, right, points[k], plans[k], options, setup, &scratch, &part.stats);
        if (m) part.matches.push_back(*m);
      }
    }
  });
  MatchResult result;
  for (const MatchResult& part : parts) {
    result.matches.insert(result.matches.end(), part.matches.begin(), part.matches.end());
    Add(part.stats, &result.stats);
  }
  RequireRowSupport(options.min_row_support, &result);
  return result;
}

}  // namespace lookout

namespace lookout {

const ParameterTable<MatchOptions>& MatchParameters() {
  using O = MatchOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Int("window_px", "SSD window side, Eq. (3-2) (odd)", "px", 3, 31,
               [](O& o) -> int& { return o.window_px; })
          .Double("min_range_m", "Nearest range searched (the largest disparity)", "m", 1, 1e6,
                  [](O& o) -> double& { return o.min_range_m; })
          .Double("max_range_m", "Farthest range searched (the smallest disparity)", "m", 1, 1e7,
                  [](O& o) -> double& { return o.max_range_m; })
          .Double("reverse_tolerance_px", "Right-to-left check, Fig. 3-7: allowed difference", "px",
                  0, 5, [](O& o) -> double& { return o.reverse_tolerance_px; })
          .Double("ambiguity_ratio",
                  "Reject when the best SSD exceeds this share of a distinct second minimum", "",
                  0.001, 1, [](O& o) -> double& { return o.ambiguity_ratio; })
          .Double("min_curvature", "Reject flat minima: SSD curvature per window pixel", "grey²", 0,
                  1e6, [](O& o) -> double& { return o.min_curvature; })
          .Double("max_relative_ssd",
                  "Reject when the best SSD exceeds this share of the template's energy", "", 0.001,
                  4, [](O& o) -> double& { return o.max_relative_ssd; })
          .Double("max_saturated_share",
                  "Reject templates with more saturated pixels (sun glitter)", "", 0, 1,
                  [](O& o) -> double& { return o.max_saturated_share; })
          .Double("glare_min_dark_share",
                  "...but match those this dark with the glare cost (a hull in glitter; 1: never)",
                  "", 0, 1, [](O& o) -> double& { return o.glare_min_dark_share; })
          .Choice("subpixel", "Sub-pixel refinement: Eq. (4-10), then Gauss-Newton",
                  {"none", "parabola", "parabola_gradient"},
                  [](O& o) -> SubpixelMethod& { return o.subpixel; })
          .Int("min_row_support", "Matches needed on the neighbouring rows (0: off)", "", 0, 8,
               [](O& o) -> int& { return o.min_row_support; });
  return table;
}

}  // namespace lookout
