#pragma once

// What `lookout record` and `lookout watch` share: Ctrl-C, status lines, the first pairs.
#include "core/live/live_recorder.h"
#include "core/live/live_stereo_source.h"

#include <optional>
#include <string>

namespace lookout::cli {

// SIGINT and SIGTERM set a flag instead of killing: the recording is closed properly.
void CatchInterrupts();
bool Interrupted();

// "left streaming 10.0 fps | right lost for 3 s (the stream ended), retry in 1.0 s | offset
// 12.3 ms", with the recorder's figures when there is one.
std::string LiveStatusLine(const LiveStereoSource& source, const RecorderStatus* recorder);

// Waits for a second of pairs (image size, frame rate), printing what the cameras do each second
// unless `quiet`; nullopt on Ctrl-C. Throws naming both cameras' states after `timeout_s`.
std::optional<StereoFrame> WaitForPairs(LiveStereoSource* source, double timeout_s, bool quiet);

// The nominal frame rate of the pairs: `fps` when given (> 0), else the measured one.
double PairRate(const LiveStereoSource& source, double fps);

}  // namespace lookout::cli
