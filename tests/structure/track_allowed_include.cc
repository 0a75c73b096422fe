// Probe: the track layer includes a layer it links (stereo). Must compile.
#include "core/stereo/measured_point.h"

namespace lookout {
double ProbeRange(const MeasuredPoint& point) { return point.range_m; }
}  // namespace lookout
