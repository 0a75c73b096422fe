#include "core/pipeline/recording_processor.h"

#include "core/geometry/rig_io.h"
#include "core/image/rectification.h"
#include "core/io/recording.h"
#include "core/io/truth_file.h"
#include "core/pipeline/pipeline.h"
#include "core/util/check.h"

#include <cstddef>
#include <filesystem>
#include <utility>
#include <vector>

namespace lookout {
namespace {

// The Pipeline for one recording, with own ship's state per frame.
class PipelineProcessor : public FrameProcessor {
 public:
  PipelineProcessor(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull,
                    std::vector<OwnShipState> own_ship, OwnShipState fallback, std::string rig_path)
      : pipeline_(rig, std::move(hull)),
        own_ship_(std::move(own_ship)),
        fallback_(fallback),
        image_size_(rig.camera(Side::kLeft).intrinsics.width_px,
                    rig.camera(Side::kLeft).intrinsics.height_px),
        rig_path_(std::move(rig_path)) {
    SetOptions(std::make_shared<const PipelineOptions>());
  }

  FrameResult Process(const StereoFrame& frame) override {
    CheckImageSize(frame);
    const auto index = static_cast<size_t>(frame.index);
    const OwnShipState own =
        frame.index >= 0 && index < own_ship_.size() ? own_ship_[index] : fallback_;
    // Read once: a swap while this frame runs takes effect with the next one.
    const std::shared_ptr<const PipelineOptions> options = this->options();
    return pipeline_.ProcessFrame(frame, own, *options);
  }
  void Reset() override { pipeline_.Reset(); }
  int AcquireManualTarget(const Eigen::Vector2d& left_px) override {
    return pipeline_.AcquireManualTarget(left_px);
  }
  void CancelTarget(int id) override { pipeline_.CancelTarget(id); }
  void CancelAllTargets() override { pipeline_.CancelAllTargets(); }
  const StereoRectification* rectification() const override { return &pipeline_.rectification(); }

 private:
  // Live cameras can deliver any size; the rig's model holds for one only.
  void CheckImageSize(const StereoFrame& frame) const {
    for (const cv::Mat* image : {&frame.left, &frame.right}) {
      LOOKOUT_CHECK(image->empty() || image->size() == image_size_)
          << "frame " << frame.index << ": the " << (image == &frame.left ? "left" : "right")
          << " image is " << image->cols << "x" << image->rows << " px, but " << rig_path_
          << " is calibrated for " << image_size_.width << "x" << image_size_.height << " px";
    }
  }

  Pipeline pipeline_;
  std::vector<OwnShipState> own_ship_;  // per frame index
  OwnShipState fallback_;               // frames without one: stopped
  cv::Size image_size_;
  std::string rig_path_;
};

}  // namespace

std::vector<OwnShipState> TruthOwnShip(const RecordingReader& recording) {
  std::vector<OwnShipState> own_ship;
  if (!recording.HasTruth()) return own_ship;
  const std::vector<Attitude> attitudes = ReadTruthAttitudes(recording.TruthPath());
  const std::vector<TruthFrame> frames = ReadTruthFrames(recording.TruthPath());
  for (size_t i = 0; i < attitudes.size(); ++i) {
    own_ship.push_back({attitudes[i], i < frames.size() ? frames[i].own_speed_kn : 0.0});
  }
  return own_ship;
}

std::unique_ptr<FrameProcessor> MakeRecordingProcessor(const RecordingReader& recording,
                                                       AttitudeFrom attitude) {
  return MakeRecordingProcessor(recording, attitude, recording.CalibrationPath());
}

std::unique_ptr<FrameProcessor> MakeRecordingProcessor(const RecordingReader& recording,
                                                       AttitudeFrom attitude,
                                                       const std::string& rig_path) {
  const StereoRig rig = LoadRig(rig_path);
  const RecordingInfo& info = recording.info();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Intrinsics& k = rig.camera(side).intrinsics;
    LOOKOUT_CHECK(k.width_px == info.width_px && k.height_px == info.height_px)
        << rig_path << ": the " << SideName(side) << " camera is calibrated for " << k.width_px
        << "x" << k.height_px << " px, but " << recording.dir() << " has " << info.width_px << "x"
        << info.height_px << " px images";
  }
  std::vector<OwnShipState> own_ship = TruthOwnShip(recording);
  for (OwnShipState& s : own_ship) {
    if (attitude == AttitudeFrom::kImages) s.attitude.reset();
    if (attitude == AttitudeFrom::kLevel) s.attitude = Attitude{};
  }
  OwnShipState fallback;
  if (attitude == AttitudeFrom::kLevel) fallback.attitude = Attitude{};
  return std::make_unique<PipelineProcessor>(rig, MakeHullPointTracker(rig, rig_path),
                                             std::move(own_ship), fallback, rig_path);
}

std::unique_ptr<FrameProcessor> MakeLiveProcessor(const std::string& rig_path,
                                                  AttitudeFrom attitude) {
  const StereoRig rig = LoadRig(rig_path);
  OwnShipState stopped;
  if (attitude == AttitudeFrom::kLevel) stopped.attitude = Attitude{};
  return std::make_unique<PipelineProcessor>(rig, MakeHullPointTracker(rig, rig_path),
                                             std::vector<OwnShipState>{}, stopped, rig_path);
}

std::unique_ptr<HullPointTracker> MakeHullPointTracker(const StereoRig& rig,
                                                       const std::string& rig_path) {
  if (rig.hull_points.empty()) return nullptr;
  return std::make_unique<HullPointTracker>(rig,
                                            std::filesystem::path(rig_path).parent_path().string());
}

}  // namespace lookout
