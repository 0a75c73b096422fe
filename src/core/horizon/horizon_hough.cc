#include "core/horizon/horizon_hough.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lookout {
namespace {

constexpr double kDegToRad = CV_PI / 180.0;

// Columns of the image (x in [0, width)) where the line y = yc + r / cos θ + tan θ (x - xc)
// stays within the rows [0, height).
int ColumnsCrossed(double theta, double r, const cv::Size& size) {
  const double xc = (size.width - 1) / 2.0, yc = (size.height - 1) / 2.0;
  const double slope = std::tan(theta), y_centre = yc + r / std::cos(theta);
  if (std::abs(slope) < 1e-9)
    return (y_centre >= 0.0 && y_centre <= size.height - 1) ? size.width : 0;
  double x_a = xc + (0.0 - y_centre) / slope, x_b = xc + (size.height - 1 - y_centre) / slope;
  if (x_a > x_b) std::swap(x_a, x_b);
  const double lo = std::max(0.0, x_a), hi = std::min(double(size.width - 1), x_b);
  return hi >= lo ? static_cast<int>(hi - lo) + 1 : 0;
}

}  // namespace

double HoughPeak::SlopeDvDu() const { return std::tan(theta_rad); }

std::vector<HoughPeak> HoughSeaSkyLines(const HorizonEdges& edges, const cv::Size& coarse_size,
                                        const SeaSkyLineOptions& options, int max_peaks) {
  const double xc = (coarse_size.width - 1) / 2.0, yc = (coarse_size.height - 1) / 2.0;
  const double max_theta = options.max_theta_deg * kDegToRad,
               step = options.theta_step_deg * kDegToRad;
  const int n_theta = 2 * static_cast<int>(std::floor(max_theta / step + 1e-9)) + 1;
  const double theta_first = -(n_theta / 2) * step;
  // r spans half the diagonal each way (ch. 7.3.6).
  const double half_diagonal = 0.5 * std::hypot(coarse_size.width, coarse_size.height);
  const int r_half = static_cast<int>(std::ceil(half_diagonal / options.rho_step_px)) + 2;
  const int n_r = 2 * r_half + 1;
  std::vector<double> sin_t(n_theta), cos_t(n_theta);
  for (int t = 0; t < n_theta; ++t) {
    sin_t[t] = std::sin(theta_first + t * step) / options.rho_step_px;
    cos_t[t] = std::cos(theta_first + t * step) / options.rho_step_px;
  }
  // One accumulator per polarity: the sea-sky line keeps one sign along its whole length,
  // while waves and glitter mix both.
  std::vector<int> accumulator[2] = {std::vector<int>(size_t(n_theta) * n_r, 0),
                                     std::vector<int>(size_t(n_theta) * n_r, 0)};
  const int tolerance_cells =
      options.orientation_tolerance_deg > 0.0
          ? static_cast<int>(std::ceil(options.orientation_tolerance_deg / options.theta_step_deg))
          : n_theta;
  for (const HorizonEdgePixel& e : edges.pixels) {
    int* acc = accumulator[e.polarity > 0 ? 1 : 0].data();
    const double dx = e.x - xc, dy = e.y - yc;
    const int own = static_cast<int>(std::lround((e.theta_rad - theta_first) / step));
    const int t_lo = std::max(0, own - tolerance_cells),
              t_hi = std::min(n_theta - 1, own + tolerance_cells);
    for (int t = t_lo; t <= t_hi; ++t) {
      // Eq. (7-11); r + r_half + 0.5 > 0, so truncation rounds (std::lround is slow here).
      const int r = static_cast<int>(-dx * sin_t[t] + dy * cos_t[t] + r_half + 0.5);
      ++acc[size_t(t) * n_r + r];
    }
  }
  // Three-cell sums along r: a line between two rows of pixels splits its votes.
  std::vector<int> summed[2];
  for (int p = 0; p < 2; ++p) {
    summed[p].assign(accumulator[p].size(), 0);
    for (int t = 0; t < n_theta; ++t) {
      const int* row = accumulator[p].data() + size_t(t) * n_r;
      int* out = summed[p].data() + size_t(t) * n_r;
      for (int r = 1; r + 1 < n_r; ++r) out[r] = row[r - 1] + row[r] + row[r + 1];
    }
  }
  const int t_reach = std::max(1, static_cast<int>(std::lround(3.0 / options.theta_step_deg)));
  const int r_reach = std::max(1, static_cast<int>(std::lround(4.0 / options.rho_step_px)));
  // A line needs this many to reach min_hough_coverage over a quarter of the width.
  const int min_votes =
      std::max(8, static_cast<int>(options.min_hough_coverage * coarse_size.width / 4));
  std::vector<HoughPeak> peaks;
  for (int p = 0; p < 2; ++p) {
    const std::vector<int>& acc = summed[p];
    for (int t = 0; t < n_theta; ++t) {
      for (int r = 1; r + 1 < n_r; ++r) {
        const int votes = acc[size_t(t) * n_r + r];
        if (votes < min_votes) continue;
        // Cheap test first: most cells are beaten by a neighbour along r.
        if (acc[size_t(t) * n_r + r - 1] > votes || acc[size_t(t) * n_r + r + 1] > votes) continue;
        // A local maximum of its neighbourhood. A short line fills the three-cell sums of a
        // run of angles alike: of those, its own angle gathers most votes in the centre cell;
        // remaining ties go to lower indices.
        const int centre_votes = accumulator[p][size_t(t) * n_r + r];
        bool is_max = true;
        for (int tt = std::max(0, t - t_reach); is_max && tt <= std::min(n_theta - 1, t + t_reach);
             ++tt) {
          for (int rr = std::max(1, r - r_reach); rr <= std::min(n_r - 2, r + r_reach); ++rr) {
            const int other = acc[size_t(tt) * n_r + rr];
            const int other_centre = accumulator[p][size_t(tt) * n_r + rr];
            const bool earlier = tt < t || (tt == t && rr < r);
            if (other > votes || (other == votes && (other_centre > centre_votes ||
                                                     (other_centre == centre_votes && earlier)))) {
              is_max = false;
              break;
            }
          }
        }
        if (!is_max) continue;
        const double theta = theta_first + t * step;
        const int* row = accumulator[p].data() + size_t(t) * n_r;
        // Centroid of the three cells: the line between the rows.
        const double centre = r + double(row[r + 1] - row[r - 1]) / votes;
        const double rho = (centre - r_half) * options.rho_step_px;
        const int columns = ColumnsCrossed(theta, rho, coarse_size);
        if (columns < coarse_size.width / 4) continue;  // a corner: too short to be the horizon
        HoughPeak peak;
        peak.found = true;
        peak.votes = votes;
        peak.theta_rad = theta;
        peak.r = rho;
        peak.polarity = p > 0 ? 1 : -1;
        peak.coverage = std::min(1.0, double(votes) / columns);
        peaks.push_back(peak);
      }
    }
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const HoughPeak& a, const HoughPeak& b) { return a.votes > b.votes; });
  if (static_cast<int>(peaks.size()) > max_peaks) peaks.resize(max_peaks);
  return peaks;
}

}  // namespace lookout
