#include "core/pipeline/own_ship_setup.h"

#include "core/io/recording.h"
#include "core/io/truth_file.h"
#include "core/util/check.h"

#include <cstddef>
#include <sstream>
#include <utility>

namespace lookout {
namespace {

// Own ship per frame index (from a truth file), and for frames beyond it.
class PerFrameOwnShip : public OwnShipSource {
 public:
  PerFrameOwnShip(std::vector<OwnShipState> per_frame, OwnShipState fallback,
                  std::string description)
      : per_frame_(std::move(per_frame)),
        fallback_(std::move(fallback)),
        description_(std::move(description)) {}

  OwnShipState At(const StereoFrame& frame) const override {
    const auto i = static_cast<size_t>(frame.index);
    return frame.index >= 0 && i < per_frame_.size() ? per_frame_[i] : fallback_;
  }
  std::string Describe() const override { return description_; }

 private:
  std::vector<OwnShipState> per_frame_;
  OwnShipState fallback_;
  std::string description_;
};

std::string Describe(const OwnShipSetup& setup, bool has_truth) {
  std::ostringstream d;
  d << "attitude "
    << (setup.attitude == AttitudeFrom::kLevel   ? "level (no roll or pitch)"
        : setup.attitude == AttitudeFrom::kTruth ? "from truth.jsonl"
                                                 : "from the sea-sky line and hull points (ch. 7)")
    << ", own speed ";
  if (setup.speed_kn) {
    d << *setup.speed_kn << " kn (given)";
  } else {
    d << (has_truth ? "from truth.jsonl" : "0 kn (no truth; give the speed)");
  }
  return d.str();
}

}  // namespace

std::unique_ptr<OwnShipSource> TruthOwnShip(const std::vector<TruthFrame>& truth,
                                            const std::vector<Attitude>& attitudes,
                                            const OwnShipSetup& setup) {
  OwnShipState fallback;
  if (setup.speed_kn) fallback.speed_kn = *setup.speed_kn;
  if (setup.attitude == AttitudeFrom::kLevel) fallback.attitude = Attitude{};
  std::vector<OwnShipState> per_frame(std::max(truth.size(), attitudes.size()), fallback);
  for (size_t i = 0; i < per_frame.size(); ++i) {
    if (!setup.speed_kn && i < truth.size()) per_frame[i].speed_kn = truth[i].own_speed_kn;
    if (setup.attitude == AttitudeFrom::kTruth && i < attitudes.size()) {
      per_frame[i].attitude = attitudes[i];
    }
  }
  return std::make_unique<PerFrameOwnShip>(std::move(per_frame), fallback,
                                           Describe(setup, !truth.empty()));
}

std::unique_ptr<OwnShipSource> RecordingOwnShip(const RecordingReader& recording,
                                                const OwnShipSetup& setup) {
  if (!recording.HasTruth()) {
    LOOKOUT_CHECK(setup.attitude != AttitudeFrom::kTruth)
        << recording.dir() << ": attitude from the truth needs truth.jsonl, which this "
        << "recording lacks";
    return TruthOwnShip({}, {}, setup);
  }
  return TruthOwnShip(ReadTruthFrames(recording.TruthPath()),
                      ReadTruthAttitudes(recording.TruthPath()), setup);
}

std::unique_ptr<OwnShipSource> LiveOwnShip(const OwnShipSetup& setup) {
  OwnShipSetup live = setup;
  if (live.attitude == AttitudeFrom::kTruth) live.attitude = AttitudeFrom::kImages;
  return TruthOwnShip({}, {}, live);
}

}  // namespace lookout
