#include "core/horizon/horizon_refine.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

namespace lookout {
namespace {

// Eq. (8-1) grey of one pixel.
inline float Grey(const cv::Mat& image, int v, int u) {
  if (image.channels() == 1) return image.ptr<uchar>(v)[u];
  const uchar* p = image.ptr<uchar>(v) + 3 * u;
  return 0.11f * p[0] + 0.59f * p[1] + 0.3f * p[2];
}

// Whether any channel of the pixels in rows [v0, v1] x columns [u0, u1] is clipped.
bool Saturated(const cv::Mat& image, int v0, int v1, int u0, int u1) {
  constexpr uchar kClipped = 240;
  const int channels = image.channels();
  for (int v = std::max(0, v0); v <= std::min(image.rows - 1, v1); ++v) {
    const uchar* row = image.ptr<uchar>(v);
    for (int i = u0 * channels; i < (u1 + 1) * channels; ++i) {
      if (row[i] >= kClipped) return true;
    }
  }
  return false;
}

// Residuals of the edges to a line.
void Residuals(const std::vector<ColumnEdge>& edges, double u0, const ImageLine& line,
               std::vector<double>* out) {
  out->resize(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) (*out)[i] = edges[i].v - line.RowAt(edges[i].u, u0);
}

void CountInliers(const std::vector<ColumnEdge>& edges, double u0, double threshold,
                  RobustLineFit* fit) {
  std::vector<double> r;
  Residuals(edges, u0, fit->line, &r);
  double sum_sq = 0.0;
  fit->inliers = 0;
  for (double x : r) {
    if (std::abs(x) >= threshold) continue;
    ++fit->inliers;
    sum_sq += x * x;
  }
  fit->rms_px = fit->inliers > 0 ? std::sqrt(sum_sq / fit->inliers) : 0.0;
}

// Weighted least squares of v = a + b (u - u0); false when the columns are degenerate.
bool WeightedFit(const std::vector<ColumnEdge>& edges, double u0, const std::vector<double>& w,
                 ImageLine* line) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < edges.size(); ++i) {
    if (w[i] <= 0.0) continue;
    const double x = edges[i].u - u0, y = edges[i].v;
    sw += w[i];
    sx += w[i] * x;
    sy += w[i] * y;
    sxx += w[i] * x * x;
    sxy += w[i] * x * y;
  }
  const double det = sw * sxx - sx * sx;
  if (sw <= 0.0 || det <= 1e-9 * sw * sw) return false;
  line->slope = (sw * sxy - sx * sy) / det;
  line->v_at_u0 = (sy - line->slope * sx) / sw;
  return true;
}

}  // namespace

ColumnScan MeasureColumnEdges(const cv::Mat& image, double u0, const ImageLine& line,
                              double half_height_px, int polarity,
                              const SeaSkyLineOptions& options) {
  ColumnScan scan;
  const int w = image.cols, h = image.rows;
  const int step =
      options.column_step_px > 0 ? options.column_step_px : std::max(1, (w + 799) / 800);
  const int k = options.strip_half_width_px;
  std::vector<float> profile;
  std::vector<float> gradient;
  for (int u = step / 2; u < w; u += step) {
    const double v_line = line.RowAt(u, u0);
    ++scan.columns_measured;
    if (v_line < 1.0 || v_line > h - 2.0) continue;
    ++scan.columns_in_view;
    const int v_lo = std::max(1, static_cast<int>(std::floor(v_line - half_height_px)));
    const int v_hi = std::min(h - 2, static_cast<int>(std::ceil(v_line + half_height_px)));
    if (v_hi - v_lo < 2) continue;
    // Profile over rows v_lo - 1 .. v_hi + 1, summed over the strip u - k .. u + k.
    const int u_lo = std::max(0, u - k), u_hi = std::min(w - 1, u + k);
    const int n = v_hi - v_lo + 3;
    profile.assign(n, 0.0f);
    for (int i = 0; i < n; ++i) {
      float sum = 0.0f;
      for (int uu = u_lo; uu <= u_hi; ++uu) sum += Grey(image, v_lo - 1 + i, uu);
      profile[i] = sum;
    }
    // Central difference at rows v_lo .. v_hi: centred on the pixel, so no half-pixel shift.
    const float norm = 0.5f / float(u_hi - u_lo + 1);
    gradient.assign(n - 2, 0.0f);
    int strongest = 0;
    for (int i = 0; i < n - 2; ++i) {
      const float difference = (profile[i + 2] - profile[i]) * norm;
      gradient[i] = polarity != 0 ? polarity * difference : std::abs(difference);
      if (gradient[i] > gradient[strongest]) strongest = i;
    }
    if (gradient[strongest] <= 0.0f) continue;
    // The sky lies above the line: the first peak from the top that is a good share of the
    // strongest is the sea-sky line; texture of the sea below it (swell, far waves) may be
    // stronger.
    const float wanted = float(options.first_edge_ratio) * gradient[strongest];
    int best = strongest;
    for (int i = 1; i < strongest; ++i) {
      if (gradient[i] >= wanted && gradient[i] >= gradient[i - 1] &&
          gradient[i] > gradient[i + 1]) {
        best = i;
        break;
      }
    }
    // The maximum must be inside the window (a peak, not a slope running out of it).
    if (best <= 0 || best >= n - 3) continue;
    // A clipped (saturated) side flattens the profile and moves its steepest point towards the
    // other side: the sun's glitter just below the horizon would lift the edge. Skip such columns.
    // Such a column neither supports nor refutes the line: it leaves the counts too.
    if (options.skip_saturated &&
        Saturated(image, v_lo - 1 + best - 3, v_lo - 1 + best + 6, u_lo, u_hi)) {
      --scan.columns_measured;
      --scan.columns_in_view;
      continue;
    }
    const double gm = gradient[best - 1], g0 = gradient[best], gp = gradient[best + 1];
    const double denom = gm - 2.0 * g0 + gp;
    const double offset = denom < 0.0 ? std::clamp(0.5 * (gm - gp) / denom, -0.5, 0.5) : 0.0;
    scan.edges.push_back({double(u), v_lo + best + offset, g0});
  }
  return scan;
}

double TextureRatioBelowAbove(const cv::Mat& image, double u0, const ImageLine& line, double gap_px,
                              int band_px) {
  double sum[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  const int step = std::max(1, image.cols / 96);
  for (int u = step / 2; u < image.cols; u += step) {
    const double v_line = line.RowAt(u, u0);
    for (int side = 0; side < 2; ++side) {  // 0 above, 1 below
      const int first = side == 0 ? static_cast<int>(std::floor(v_line - gap_px)) - band_px
                                  : static_cast<int>(std::ceil(v_line + gap_px));
      for (int v = std::max(0, first); v < std::min(image.rows - 1, first + band_px); ++v) {
        sum[side] += std::abs(Grey(image, v + 1, u) - Grey(image, v, u));
        ++count[side];
      }
    }
  }
  if (count[0] == 0 || count[1] == 0) return 1.0;
  return (sum[1] / count[1] + 1.0) / (sum[0] / count[0] + 1.0);
}

RobustLineFit FitLineRansac(const std::vector<ColumnEdge>& edges, double u0,
                            const ImageLine& initial, const SeaSkyLineOptions& options) {
  RobustLineFit fit;
  if (edges.size() < 2) return fit;
  const double t = options.inlier_threshold_px, t2 = t * t;
  const auto msac_cost = [&](const ImageLine& line) {
    double cost = 0.0;
    for (const ColumnEdge& e : edges) cost += std::min(t2, std::pow(e.v - line.RowAt(e.u, u0), 2));
    return cost;
  };
  ImageLine best = initial;
  double best_cost = msac_cost(initial);
  // Fixed seed: the same image always gives the same line.
  cv::RNG rng(0x5ea5c71e);
  const int n = static_cast<int>(edges.size());
  const double min_span = 0.1 * (edges.back().u - edges.front().u);
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const ColumnEdge& a = edges[rng.uniform(0, n)];
    const ColumnEdge& b = edges[rng.uniform(0, n)];
    if (std::abs(b.u - a.u) < std::max(1.0, min_span)) continue;  // short pairs tilt wildly
    ImageLine candidate;
    candidate.slope = (b.v - a.v) / (b.u - a.u);
    candidate.v_at_u0 = a.v + candidate.slope * (u0 - a.u);
    const double cost = msac_cost(candidate);
    if (cost < best_cost) {
      best_cost = cost;
      best = candidate;
    }
  }
  return FitLineIrls(edges, u0, best, options);
}

RobustLineFit FitLineIrls(const std::vector<ColumnEdge>& edges, double u0, const ImageLine& initial,
                          const SeaSkyLineOptions& options) {
  RobustLineFit fit;
  fit.line = initial;
  if (edges.size() < 2) return fit;
  // Only edges within this of the line take part in the scale and the fit: far ones are other
  // edges (a ship's hull, a wave), not noise on this one.
  const double reach = 3.0 * options.inlier_threshold_px;
  std::vector<double> r, w(edges.size()), near;
  bool ok = false;
  for (int it = 0; it < 30; ++it) {
    Residuals(edges, u0, fit.line, &r);
    near.clear();
    for (double x : r) {
      if (std::abs(x) < reach) near.push_back(std::abs(x));
    }
    if (near.size() < 2) break;
    std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
    const double scale = std::max(options.min_scale_px, 1.4826 * near[near.size() / 2]);
    for (size_t i = 0; i < r.size(); ++i) {
      const double a = std::abs(r[i]);
      if (a >= reach) {
        w[i] = 0.0;
      } else if (options.robust_loss == RobustLoss::kTukey) {
        const double c = 4.685 * scale, q = a / c;
        w[i] = q < 1.0 ? (1.0 - q * q) * (1.0 - q * q) : 0.0;
      } else {
        const double c = 1.345 * scale;
        w[i] = a <= c ? 1.0 : c / a;
      }
    }
    ImageLine next;
    if (!WeightedFit(edges, u0, w, &next)) break;
    ok = true;
    const double change =
        std::abs(next.v_at_u0 - fit.line.v_at_u0) + std::abs(next.slope - fit.line.slope) * 1000.0;
    fit.line = next;
    if (change < 1e-4) break;
  }
  fit.ok = ok;
  CountInliers(edges, u0, options.inlier_threshold_px, &fit);
  return fit;
}

}  // namespace lookout
