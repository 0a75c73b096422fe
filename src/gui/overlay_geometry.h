#pragma once

#include "core/pipeline/frame_result.h"
#include "gui/display_frame.h"

namespace lookout {
class StereoRectification;
}

namespace lookout::gui {

// Salient points and verified matches of `result` in original image pixels, through the
// rectification they were found in (none: the rectified positions as they are).
OverlayGeometry MakeOverlayGeometry(const FrameResult& result,
                                    const StereoRectification* rectification);

}  // namespace lookout::gui
