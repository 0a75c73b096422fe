#include "core/horizon/hull_point_match.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

namespace lookout {

cv::Mat GreyFloat(const cv::Mat& image) {
  LOOKOUT_CHECK(!image.empty()) << "empty image";
  LOOKOUT_CHECK(image.depth() == CV_8U || image.depth() == CV_16U || image.depth() == CV_32F)
      << "images must be 8- or 16-bit (or float), got OpenCV depth " << image.depth();
  cv::Mat f;
  image.convertTo(f, CV_32F, image.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  if (f.channels() == 1) return f;
  cv::Mat grey;
  constexpr float kThird = 1.0f / 3.0f;
  if (f.channels() == 3) {
    cv::transform(f, grey, cv::Matx13f(kThird, kThird, kThird));
  } else if (f.channels() == 4) {
    cv::transform(f, grey, cv::Matx14f(kThird, kThird, kThird, 0.0f));  // alpha ignored
  } else {
    LOOKOUT_CHECK(false) << "images must have 1, 3 or 4 channels, got " << f.channels();
  }
  return grey;
}

namespace {

constexpr int kLanczos = 4;  // taps each side of the windowed-sinc interpolation

// Weights w[k] and their derivatives d[k] for the 2a samples at offsets k - a + 1 (k = 0 ..
// 2a - 1) from floor(x), for a position `frac` = x - floor(x) in [0, 1): the Lanczos kernel
// sinc(t) sinc(t / a), normalised to sum 1 at every phase.
void LanczosWeights(double frac, int a, double* w, double* d) {
  double sum = 0.0, sum_d = 0.0;
  for (int k = 0; k < 2 * a; ++k) {
    const double t = frac - (k - a + 1);
    if (std::abs(t) < 1e-9) {
      w[k] = 1.0;
      d[k] = 0.0;
    } else if (std::abs(t) >= a) {
      w[k] = 0.0;
      d[k] = 0.0;
    } else {
      const double pt = M_PI * t, pa = M_PI * t / a;
      const double s1 = std::sin(pt), s2 = std::sin(pa), c1 = std::cos(pt), c2 = std::cos(pa);
      w[k] = a * s1 * s2 / (pt * pt);
      d[k] = a / (M_PI * M_PI) *
             ((M_PI * c1 * s2 + M_PI / a * s1 * c2) / (t * t) - 2.0 * s1 * s2 / (t * t * t));
    }
    sum += w[k];
    sum_d += d[k];
  }
  for (int k = 0; k < 2 * a; ++k) {
    d[k] = (d[k] * sum - w[k] * sum_d) / (sum * sum);
    w[k] /= sum;
  }
}

// Eq. (4-10): vertex of the parabola through (-1, a), (0, b), (1, c); 0 when not a maximum.
double ParabolaPeak(double a, double b, double c) {
  const double d = a - 2.0 * b + c;
  if (d >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / d, -0.5, 0.5);
}

double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    syy += y[i] * y[i];
    sxy += x[i] * y[i];
  }
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  if (vx <= 0.0 || vy <= 0.0) return 0.0;
  return (sxy - sx * sy / n) / std::sqrt(vx * vy);
}

// Gauss-Newton (Lucas-Kanade) on (shift, gain, offset): image(o0 + x + s) = gain T(x) + offset
// over all template pixels x, the image interpolated by windowed sinc (Lanczos, 4 lobes): the
// template stays on its own pixels, so only one interpolation error enters, and a small one.
// `shift` in: start, out: result.
bool RefineShift(const cv::Mat& roi, const cv::Mat& tmpl, const Eigen::Vector2i& o0,
                 int max_iterations, Eigen::Vector2d* shift, double* score) {
  const int n = tmpl.rows * tmpl.cols;
  std::vector<double> iv(static_cast<size_t>(n)), tv(static_cast<size_t>(n));
  std::vector<Eigen::Vector2d> grad(static_cast<size_t>(n));
  for (int y = 0, i = 0; y < tmpl.rows; ++y) {
    for (int x = 0; x < tmpl.cols; ++x, ++i) tv[static_cast<size_t>(i)] = tmpl.at<float>(y, x);
  }
  // Every template pixel lands at the same sub-pixel phase: one set of weights per shift.
  const auto sample = [&](const Eigen::Vector2d& s) {
    const double x0 = o0.x() + s.x(), y0 = o0.y() + s.y();
    if (x0 < kLanczos - 1.0 || y0 < kLanczos - 1.0 || x0 + tmpl.cols - 1 >= roi.cols - kLanczos ||
        y0 + tmpl.rows - 1 >= roi.rows - kLanczos) {
      return false;
    }
    const int ix = static_cast<int>(std::floor(x0)), iy = static_cast<int>(std::floor(y0));
    double wx[2 * kLanczos], wy[2 * kLanczos], dx[2 * kLanczos], dy[2 * kLanczos];
    LanczosWeights(x0 - ix, kLanczos, wx, dx);
    LanczosWeights(y0 - iy, kLanczos, wy, dy);
    for (int y = 0, i = 0; y < tmpl.rows; ++y) {
      for (int x = 0; x < tmpl.cols; ++x, ++i) {
        double value = 0.0, gx = 0.0, gy = 0.0;
        for (int j = 0; j < 2 * kLanczos; ++j) {
          const float* row = roi.ptr<float>(iy + y - kLanczos + 1 + j) + (ix + x - kLanczos + 1);
          double along = 0.0, along_dx = 0.0;
          for (int k = 0; k < 2 * kLanczos; ++k) {
            along += wx[k] * row[k];
            along_dx += dx[k] * row[k];
          }
          value += wy[j] * along;
          gx += wy[j] * along_dx;
          gy += dy[j] * along;
        }
        iv[static_cast<size_t>(i)] = value;
        grad[static_cast<size_t>(i)] = Eigen::Vector2d(gx, gy);
      }
    }
    return true;
  };
  Eigen::Vector2d s = *shift;
  if (!sample(s)) return false;
  // Gain and offset by linear regression at the start.
  double gain = 1.0, offset = 0.0;
  {
    double si = 0, st = 0, stt = 0, sit = 0;
    for (size_t i = 0; i < iv.size(); ++i) {
      si += iv[i];
      st += tv[i];
      stt += tv[i] * tv[i];
      sit += iv[i] * tv[i];
    }
    const double var = stt - st * st / n;
    if (var <= 0.0) return false;
    gain = (sit - si * st / n) / var;
    offset = (si - gain * st) / n;
  }
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    for (size_t i = 0; i < iv.size(); ++i) {
      // d r / d (sx, sy, gain, offset) for r = I(o0 + x + s) - gain T(x) - offset.
      const Eigen::Vector4d j(grad[i].x(), grad[i].y(), -tv[i], -1.0);
      const double r = iv[i] - gain * tv[i] - offset;
      jtj += j * j.transpose();
      jtr += j * r;
    }
    const Eigen::Vector4d delta = -jtj.ldlt().solve(jtr);
    if (!delta.allFinite()) return false;
    s += delta.head<2>();
    gain += delta(2);
    offset += delta(3);
    if (s.cwiseAbs().maxCoeff() > 1.5 || gain <= 0.0 || !sample(s)) return false;
    if (delta.head<2>().norm() < 1e-5) break;
  }
  *shift = s;
  *score = Correlation(iv, tv);
  return true;
}

}  // namespace

double SampleLanczos(const cv::Mat& grey, double x, double y, int a, Eigen::Vector2d* gradient) {
  LOOKOUT_CHECK(a >= 1 && a <= 4) << "Lanczos lobes must be 1 to 4, got " << a;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  double wx[8], wy[8], dx[8], dy[8];
  LanczosWeights(x - x0, a, wx, dx);
  LanczosWeights(y - y0, a, wy, dy);
  double value = 0.0, gx = 0.0, gy = 0.0;
  for (int j = 0; j < 2 * a; ++j) {
    const float* row = grey.ptr<float>(y0 - a + 1 + j);
    double along = 0.0, along_dx = 0.0;
    for (int i = 0; i < 2 * a; ++i) {
      const double v = row[x0 - a + 1 + i];
      along += wx[i] * v;
      along_dx += dx[i] * v;
    }
    value += wy[j] * along;
    gx += wy[j] * along_dx;
    gy += dy[j] * along;
  }
  if (gradient) *gradient = Eigen::Vector2d(gx, gy);
  return value;
}

TemplateLocation LocateTemplate(const cv::Mat& image, const cv::Mat& grey_template,
                                const Eigen::Vector2d& expected_origin,
                                const HullPointOptions& options) {
  TemplateLocation out;
  const int radius = static_cast<int>(std::ceil(options.search_radius_px));
  const int ex = static_cast<int>(std::lround(expected_origin.x()));
  const int ey = static_cast<int>(std::lround(expected_origin.y()));
  // Template origins searched, and the image around them (room for the interpolation).
  const cv::Rect image_rect(0, 0, image.cols, image.rows);
  const cv::Rect origins =
      cv::Rect(ex - radius, ey - radius, 2 * radius + 1, 2 * radius + 1) &
      cv::Rect(0, 0, image.cols - grey_template.cols + 1, image.rows - grey_template.rows + 1);
  if (origins.width < 3 || origins.height < 3) {
    out.failure = "out of view";
    return out;
  }
  const int pad = kLanczos + 1;
  const cv::Rect roi =
      cv::Rect(origins.x - pad, origins.y - pad, origins.width + grey_template.cols - 1 + 2 * pad,
               origins.height + grey_template.rows - 1 + 2 * pad) &
      image_rect;
  const cv::Mat grey = GreyFloat(image(roi));
  cv::Mat ncc;
  cv::matchTemplate(grey, grey_template, ncc, cv::TM_CCOEFF_NORMED);
  // Result pixel (x, y) is the template at roi + (x, y); look only at the searched origins.
  const cv::Rect searched(origins.x - roi.x, origins.y - roi.y, origins.width, origins.height);
  double best = 0.0;
  cv::Point peak;
  cv::minMaxLoc(ncc(searched), nullptr, &best, nullptr, &peak);
  out.score = best;
  if (!std::isfinite(best) || best < options.min_score) {
    out.failure = "no match (correlation " + std::to_string(best) + ")";
    return out;
  }
  if (peak.x == 0 || peak.y == 0 || peak.x == searched.width - 1 || peak.y == searched.height - 1) {
    out.failure = "best match at the edge of the search area";
    return out;
  }
  peak += searched.tl();
  const auto at = [&ncc](int x, int y) { return static_cast<double>(ncc.at<float>(y, x)); };
  Eigen::Vector2d sub(ParabolaPeak(at(peak.x - 1, peak.y), best, at(peak.x + 1, peak.y)),
                      ParabolaPeak(at(peak.x, peak.y - 1), best, at(peak.x, peak.y + 1)));
  if (options.subpixel == HullSubPixel::kGaussNewton) {
    double score = 0.0;
    if (!RefineShift(grey, grey_template, Eigen::Vector2i(peak.x, peak.y), options.max_iterations,
                     &sub, &score)) {
      out.failure = "sub-pixel refinement diverged or reached the image border";
      return out;
    }
    out.score = score;
    if (score < options.min_score) {
      out.failure = "no match after refinement (correlation " + std::to_string(score) + ")";
      return out;
    }
  }
  out.origin = Eigen::Vector2d(roi.x + peak.x, roi.y + peak.y) + sub;
  out.found = true;
  return out;
}

}  // namespace lookout
