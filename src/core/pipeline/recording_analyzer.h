#pragma once

#include "core/pipeline/frame_analyzer.h"
#include "core/pipeline/own_ship_setup.h"
#include "core/pipeline/pipeline.h"

#include <memory>
#include <string>

namespace lookout {

class RecordingReader;

// The Pipeline as a worker's FrameAnalyzer: own ship from `own_ship` for each frame; a frame
// whose images differ in size from the rig's cameras fails with a message naming `rig_path`.
std::unique_ptr<FrameAnalyzer> MakePipelineAnalyzer(const StereoRig& rig,
                                                    std::unique_ptr<HullPointTracker> hull,
                                                    std::unique_ptr<OwnShipSource> own_ship,
                                                    const std::string& rig_path);

// The Pipeline for a recording: the rig from `rig_path` (empty: the recording's own
// calibration.yaml) with its hull points, own ship by RecordingOwnShip(recording, setup).
// Throws lookout::Error naming the file when the rig, a hull-point template or the truth does
// not load, or when the rig's image size differs from the recording's.
std::unique_ptr<FrameAnalyzer> MakeRecordingAnalyzer(const RecordingReader& recording,
                                                     const OwnShipSetup& setup = {},
                                                     const std::string& rig_path = {});

// The Pipeline for live cameras (issue 8): the rig from `rig_path` with its hull points, own
// ship by LiveOwnShip(setup, nav). Throws lookout::Error naming the file when the rig or a template
// does not load.
std::unique_ptr<FrameAnalyzer> MakeLiveAnalyzer(const std::string& rig_path,
                                                const OwnShipSetup& setup = {},
                                                std::shared_ptr<const NavFeed> nav = nullptr);

// The tracker of a rig's hull points, templates read beside the rig file; null when the rig
// has none.
std::unique_ptr<HullPointTracker> MakeHullPointTracker(const StereoRig& rig,
                                                       const std::string& rig_path);

// Throws lookout::Error naming both when the rig's cameras are not calibrated for the
// recording's image size.
void CheckRigFitsRecording(const StereoRig& rig, const std::string& rig_path,
                           const RecordingReader& recording);

}  // namespace lookout
