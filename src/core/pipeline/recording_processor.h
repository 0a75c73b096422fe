#pragma once

#include "core/pipeline/frame_processor.h"

#include <memory>

namespace lookout {

class RecordingReader;

// The Pipeline for a recording: its rig from calibration.yaml; own ship's attitude and speed
// from truth.jsonl when present (simulations), else level and stopped. Throws lookout::Error
// naming the file when the calibration or the truth does not load.
std::unique_ptr<FrameProcessor> MakeRecordingProcessor(const RecordingReader& recording);

}  // namespace lookout
