// Probe: the track layer includes a layer above it (pipeline). Must not compile.
#include "core/pipeline/frame_result.h"

namespace lookout {
int ProbeTargets(const FrameResult& result) { return static_cast<int>(result.targets.size()); }
}  // namespace lookout
