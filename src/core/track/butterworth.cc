#include "core/track/butterworth.h"

#include <cmath>

namespace lookout {

void Butterworth2::SetInterval(double dt_s) {
  dt_s_ = dt_s;
  // Bilinear transform of H(s) = ωc² / (s² + √2 ωc s + ωc²) with ωc pre-warped.
  const double k = std::tan(M_PI * cutoff_hz_ * dt_s);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k2);
  b0_ = k2 * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k2 - 1.0) * norm;
  a2_ = (1.0 - std::sqrt(2.0) * k + k2) * norm;
}

double Butterworth2::Filter(double x, double dt_s) {
  // At or above Nyquist the filter cannot act: pass the sample through.
  if (cutoff_hz_ <= 0.0 || !(dt_s > 0.0) || cutoff_hz_ * dt_s >= 0.5) {
    x1_ = x2_ = y1_ = y2_ = x;
    started_ = true;
    return x;
  }
  if (!started_) {
    x1_ = x2_ = y1_ = y2_ = x;
    started_ = true;
    SetInterval(dt_s);
    return x;
  }
  if (std::abs(dt_s - dt_s_) > 1e-3 * dt_s_) SetInterval(dt_s);
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

}  // namespace lookout
