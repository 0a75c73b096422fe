#pragma once

namespace lookout {

// Second-order Butterworth low-pass (Eq. 4-11 with n = 2, |G(ω)|² = 1 / (1 + (ω/ωc)⁴)),
// discretised by the bilinear transform with pre-warping so the -3 dB point stays at the
// cut-off. Smooths a cluster's disparity through the sequence (ch. 4.4, Fig. 4-11). The sample
// interval may change from call to call (frames are not perfectly regular); the coefficients
// follow it. The first sample sets the filter to rest at that value, so there is no start-up
// transient from zero.
class Butterworth2 {
 public:
  explicit Butterworth2(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}

  // Filters one sample taken dt_s after the previous one.
  double Filter(double x, double dt_s);
  double value() const { return y1_; }
  bool started() const { return started_; }

 private:
  void SetInterval(double dt_s);

  double cutoff_hz_;
  double dt_s_ = 0.0;
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool started_ = false;
};

}  // namespace lookout
