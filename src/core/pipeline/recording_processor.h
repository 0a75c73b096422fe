#pragma once

#include "core/pipeline/frame_processor.h"
#include "core/pipeline/pipeline.h"

#include <memory>
#include <string>
#include <vector>

namespace lookout {

class RecordingReader;

// Where the pipeline takes own ship's roll and pitch from.
enum class AttitudeFrom { kImages, kTruth, kLevel };

// The Pipeline for a recording: its rig from calibration.yaml with its hull points; own ship's
// speed from truth.jsonl when present (simulations), else stopped; attitude as `attitude`
// says (kTruth without a truth file: measured from the images). Throws lookout::Error naming
// the file when the calibration, a hull-point template or the truth does not load.
std::unique_ptr<FrameProcessor> MakeRecordingProcessor(
    const RecordingReader& recording, AttitudeFrom attitude = AttitudeFrom::kImages);
// The same with another rig file than the recording's own (a new calibration; hull-point
// templates read beside it). Throws lookout::Error naming the file when it does not load or
// its cameras' image size differs from the recording's.
std::unique_ptr<FrameProcessor> MakeRecordingProcessor(const RecordingReader& recording,
                                                       AttitudeFrom attitude,
                                                       const std::string& rig_path);

// The Pipeline for live cameras (issue 8): the rig from `rig_path` with its hull points, own
// ship stopped, attitude from the images or level (kTruth means kImages: there is no truth).
// Frames whose images differ in size from the rig's cameras fail with a message naming both.
// Throws lookout::Error naming the file when the rig or a template does not load.
std::unique_ptr<FrameProcessor> MakeLiveProcessor(const std::string& rig_path,
                                                  AttitudeFrom attitude = AttitudeFrom::kImages);

// The tracker of a rig's hull points, templates read beside the rig file; null when the rig
// has none.
std::unique_ptr<HullPointTracker> MakeHullPointTracker(const StereoRig& rig,
                                                       const std::string& rig_path);

// Own ship per frame from a recording's truth.jsonl (attitude as the left camera saw it, speed
// over ground); empty when it has none. Throws lookout::Error naming the file when it is bad.
std::vector<OwnShipState> TruthOwnShip(const RecordingReader& recording);

}  // namespace lookout
