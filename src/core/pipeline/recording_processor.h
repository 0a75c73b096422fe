#pragma once

#include "core/pipeline/frame_processor.h"
#include "core/pipeline/pipeline.h"

#include <memory>
#include <vector>

namespace lookout {

class RecordingReader;

// The Pipeline for a recording: its rig from calibration.yaml; own ship's attitude and speed
// from truth.jsonl when present (simulations), else level and stopped. Throws lookout::Error
// naming the file when the calibration or the truth does not load.
std::unique_ptr<FrameProcessor> MakeRecordingProcessor(const RecordingReader& recording);

// Own ship per frame from a recording's truth.jsonl (attitude as the left camera saw it, speed
// over ground); empty when it has none. Throws lookout::Error naming the file when it is bad.
std::vector<OwnShipState> TruthOwnShip(const RecordingReader& recording);

}  // namespace lookout
