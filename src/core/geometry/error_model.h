#pragma once

#include <Eigen/Core>

namespace lookout {

// The stereo error model of ch. 4.1 and 4.2. These functions use the dissertation's frame of
// Fig. 4-5: cameras at (-L_B/2, 0, 0) and (+L_B/2, 0, 0), focal length 1, optical axes along Z.

// Eq. (4-3): relative depth error ΔD/D of a point at P(0, 0, D) when both cameras have an
// orientation error Δα, with k = D/L_B:
//   ΔD/D = (1 + 4k²) tan Δα / (2k (1 - 2k tan Δα)).
// Returns +infinity when the denominator is <= 0 (the rays no longer meet in front of the rig).
double OrientationDepthErrorRatio(double k, double delta_alpha_rad);

// Eq. (4-8): a matching error of δ pixels as ε in normalised image coordinates (focal length 1)
// for an image N pixels wide over a horizontal view θ: ε = (2δ/N) tan(θ/2).
double MatchingErrorNormalized(double match_error_px, int width_px, double hfov_deg);

// Result of Eq. (4-7).
struct StereoPointError {
  // [X'-X, Y'-Y, Z'-Z], metres. It points along the left camera's ray through P (from
  // (-L_B/2, 0, 0) to P), since only x_r is perturbed. When unbounded, each component is
  // ±infinity with the sign of that ray's component, or 0 where the ray's component is 0.
  Eigen::Vector3d error_m = Eigen::Vector3d::Zero();
  // False when L_B <= εZ: the perturbed disparity is zero or negative, so the reconstructed
  // point can be at infinity.
  bool bounded = true;
};

// Eq. (4-7): the 3D error when x_r is matched ε off (normalised units, Eq. 4-8):
//   [X'-X, Y'-Y, Z'-Z] = εZ / (L_B - εZ) · [L_B/2 + X, Y, Z].
// point_m is P(X, Y, Z) with Z > 0; ε may be negative (matched on the other side).
StereoPointError TriangulationErrorFromMatching(const Eigen::Vector3d& point_m, double baseline_m,
                                                double epsilon);

// Eq. (4-12): the dissertation's approximation of Eq. (4-7) on the axis for L_B >> εZ:
//   ΔZ/Z ≈ εZ / L_B = (2δ/N) tan(θ/2) Z / L_B   (its numbers N=720, δ=0.1, θ=45°: 1.1e-4 Z/L_B).
double ApproxRelativeRangeError(double range_m, double baseline_m, double epsilon);

// A rig's range error from matching alone (no calibration or orientation error), on the
// optical axis of the rig (X = Y = 0 in Eq. 4-7).
//
// Sign convention: +δ shifts x_r towards x_l, so the disparity shrinks and the range is
// overestimated: Z'-Z = εZ²/(L_B - εZ) > 0. -δ gives Z'-Z = -εZ²/(L_B + εZ), always bounded and
// always smaller in magnitude. RangeErrorM reports the +δ side, the larger magnitude (the
// worst case); RangeErrorMinusDeltaM reports the -δ side.
struct StereoErrorModel {
  double baseline_m = 8.14;     // L_B, distance between the optical centres
  double hfov_deg = 43.0;       // θ, horizontal angle of view
  int width_px = 720;           // N, horizontal image size
  double match_error_px = 0.1;  // δ, matching error (ch. 4.4: ±0.1 px with sub-pixel and LPF)

  // Throws lookout::Error when a value is zero, negative, NaN or out of range; the message
  // starts with the field's name and a colon ("baseline_m: ..."), so callers can name their own
  // option or key instead.
  void Check() const;
  // ε of Eq. (4-8).
  double Epsilon() const;
  // Z'-Z for +δ at range_m (Eq. 4-7, X = Y = 0); +infinity where L_B <= εZ.
  double RangeErrorM(double range_m) const;
  // Z'-Z for -δ at range_m (Eq. 4-7 with -ε, X = Y = 0); negative.
  double RangeErrorMinusDeltaM(double range_m) const;
  // 100 · RangeErrorM / range_m; +infinity where unbounded.
  double RangeErrorPercent(double range_m) const;
  // The range at which RangeErrorPercent reaches percent: from Eq. (4-7) with X = Y = 0,
  // εZ / (L_B - εZ) = p gives Z = p L_B / (ε (1 + p)), p = percent / 100.
  double RangeAtPercent(double percent) const;
  // Beyond this range (L_B / ε) the +δ error is unbounded.
  double UnboundedBeyondM() const;
};

}  // namespace lookout
