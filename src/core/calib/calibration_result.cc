#include "core/calib/calibration_result.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lookout {

double RmsError(const std::vector<PointResidual>& residuals) {
  if (residuals.empty()) return 0.0;
  double sum = 0.0;
  for (const PointResidual& r : residuals) sum += r.error_px * r.error_px;
  return std::sqrt(sum / residuals.size());
}

std::vector<int> WorstResiduals(const std::vector<PointResidual>& residuals, int count) {
  std::vector<int> order(residuals.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return residuals[a].error_px > residuals[b].error_px; });
  order.resize(std::min<size_t>(order.size(), std::max(count, 0)));
  return order;
}

}  // namespace lookout
