#pragma once

#include "core/io/nav_log.h"
#include "core/io/stereo_frame.h"
#include "core/nav/own_ship_state.h"
#include "core/pipeline/own_ship_input.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

class NavFeed;
class RecordingReader;
struct TruthFrame;

// Where the pipeline takes own ship's roll and pitch from.
enum class AttitudeFrom { kImages, kTruth, kLevel };

// How own ship's motion is known in a run. The one setup of the CLI, the GUI and the tests.
struct OwnShipSetup {
  AttitudeFrom attitude = AttitudeFrom::kImages;
  // Speed over ground given by the user, along the heading (no heading, no position): it
  // overrides the recording's nav.nmea and truth.
  std::optional<double> speed_kn;
  // Stale limits and heading priority for navigation sentences (nav.nmea).
  OwnShipOptions nav;
};

// Own ship for each frame of a run (the navigation sensors of a real ship plug in here).
class OwnShipSource {
 public:
  virtual ~OwnShipSource() = default;
  // Own ship at the frame's capture.
  virtual OwnShipInput At(const StereoFrame& frame) const = 0;
  // One line for reports: where attitude and own motion come from.
  virtual std::string Describe() const = 0;
};

// Own ship for a recording. Attitude as `setup.attitude` says (kTruth from its truth.jsonl).
// Heading, velocity over ground and position: the given speed if there is one; else from its
// nav.nmea when it has one (NavOwnShip: the truth then serves evaluation only); else from its
// truth.jsonl (simulations before nav.nmea); else unknown, and targets' motion is relative.
// Throws lookout::Error naming the recording when kTruth is asked of one without truth, or
// naming the file when the truth does not load.
std::unique_ptr<OwnShipSource> RecordingOwnShip(const RecordingReader& recording,
                                                const OwnShipSetup& setup);
// From truth already read (`truth` and `attitudes` per frame; either may be empty): attitude as
// `setup.attitude` says; heading, velocity and position from the truth unless a speed is given.
std::unique_ptr<OwnShipSource> TruthOwnShip(const std::vector<TruthFrame>& truth,
                                            const std::vector<Attitude>& attitudes,
                                            const OwnShipSetup& setup);
// Own ship from a navigation log (a recording's nav.nmea): at each frame's capture time, every
// sentence received up to it goes through nav's NavDecoder into its OwnShipState, whose
// snapshot then gives heading, COG/SOG and position (each when valid, not stale), as a live
// input would have had them. Frames may come in any order (a seek replays the last seconds).
// Attitude comes from `attitude` (its other quantities are ignored). `log_name` names the log
// in Describe(), with what it holds and its bad lines.
std::unique_ptr<OwnShipSource> NavOwnShip(const NavLog& log, const std::string& log_name,
                                          std::unique_ptr<OwnShipSource> attitude,
                                          const OwnShipOptions& options = {});
// Own ship for live cameras: no truth (kTruth means kImages); unknown unless a speed is given,
// or, with a `feed`, from the navigation inputs feeding it (a given speed still overrides them).
std::unique_ptr<OwnShipSource> LiveOwnShip(const OwnShipSetup& setup,
                                           std::shared_ptr<const NavFeed> feed = nullptr);

}  // namespace lookout
