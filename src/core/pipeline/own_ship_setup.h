#pragma once

#include "core/io/stereo_frame.h"
#include "core/pipeline/pipeline.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

class RecordingReader;
struct TruthFrame;

// Where the pipeline takes own ship's roll and pitch from.
enum class AttitudeFrom { kImages, kTruth, kLevel };

// How own ship's motion is known in a run. The one setup of the CLI, the GUI and the tests.
struct OwnShipSetup {
  AttitudeFrom attitude = AttitudeFrom::kImages;
  // Speed over ground given by the user; without it the truth's (simulations), else stopped.
  std::optional<double> speed_kn;
};

// Own ship for each frame of a run (the navigation sensors of a real ship plug in here).
class OwnShipSource {
 public:
  virtual ~OwnShipSource() = default;
  // Own ship at the frame's capture.
  virtual OwnShipState At(const StereoFrame& frame) const = 0;
  // One line for reports: where attitude and speed come from.
  virtual std::string Describe() const = 0;
};

// Own ship for a recording: from its truth.jsonl where it has one (speed, and attitude with
// kTruth), else stopped. Throws lookout::Error naming the recording when kTruth is asked of
// one without truth, or naming the file when the truth does not load.
std::unique_ptr<OwnShipSource> RecordingOwnShip(const RecordingReader& recording,
                                                const OwnShipSetup& setup);
// The same from truth already read (`truth` and `attitudes` per frame; either may be empty).
std::unique_ptr<OwnShipSource> TruthOwnShip(const std::vector<TruthFrame>& truth,
                                            const std::vector<Attitude>& attitudes,
                                            const OwnShipSetup& setup);
// Own ship for live cameras: no truth (kTruth means kImages), stopped unless a speed is given.
std::unique_ptr<OwnShipSource> LiveOwnShip(const OwnShipSetup& setup);

}  // namespace lookout
