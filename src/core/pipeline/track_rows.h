#pragma once

#include "core/io/track_csv.h"
#include "core/pipeline/frame_result.h"

namespace lookout {

// A target of a processed frame as one row of a tracks file (`lookout process`), with its
// identity from the frame's AIS fusion (FrameResult::identities).
TrackRow ToTrackRow(const FrameResult& frame, const Target& target);

}  // namespace lookout
