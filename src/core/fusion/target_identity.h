#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace lookout {

// Where a target on the display comes from: the cameras alone (no AIS partner: the small craft
// AIS and radar miss), AIS alone (outside the view or beyond camera range), or both (fused).
enum class TargetSource { kCamera, kAis, kFused };
const char* TargetSourceName(TargetSource source);  // "camera", "AIS", "fused"

// Who a camera target is (FrameResult::identities, by target id): kept out of track's Target,
// which the tracker alone fills.
struct TargetIdentity {
  int target_id = 0;
  TargetSource source = TargetSource::kCamera;  // kCamera or kFused
  uint32_t mmsi = 0;                            // fused: the AIS partner's; else 0
  std::string name;                             // fused: the AIS name (empty until sent)
  double fused_since_s = 0.0;
  // Not fused yet, but the best pair in its gate for less than associate_after_s: the AIS
  // station it is being paired with (0: none). Displays say "pairing", not "no AIS".
  uint32_t candidate_mmsi = 0;
  // Its gate holds a free AIS contact nearly as well as its pair (within
  // FusionOptions::ambiguity_margin): no new association; one held stays until the rival is the
  // better. Displays may say "AIS ambiguous".
  bool ambiguous = false;
  // This frame's camera minus AIS (NaN when not fused or not compared this frame): range in
  // per cent of the AIS range, bearing in degrees (clockwise positive).
  double range_residual_pct = std::numeric_limits<double>::quiet_NaN();
  double bearing_residual_deg = std::numeric_limits<double>::quiet_NaN();
};

// Count, mean and s.d. of a stream of samples (Welford's update: no loss of precision).
struct RunningStat {
  long count = 0;
  double mean = 0.0;
  double m2 = 0.0;  // sum of squared deviations from the mean
  void Add(double x) {
    ++count;
    const double d = x - mean;
    mean += d / static_cast<double>(count);
    m2 += d * (x - mean);
  }
  double sd() const { return count > 1 ? std::sqrt(m2 / static_cast<double>(count - 1)) : 0.0; }
};

// The camera-minus-AIS residuals of every fused pair in state tracking, one sample per pair per
// frame, since the start (or the last reset): a live check of the rig's calibration against
// the error model. A range mean of a few per cent is a calibration bias (Eq. 4-7); an s.d.
// much above the tracks' range s.d. an error model that is too optimistic.
struct AisResiduals {
  RunningStat range_pct;
  RunningStat bearing_deg;
};

}  // namespace lookout
