#include "core/pipeline/recording_analyzer.h"

#include "core/geometry/rig_io.h"
#include "core/image/rectification.h"
#include "core/io/recording.h"
#include "core/util/check.h"

#include <filesystem>
#include <utility>

namespace lookout {
namespace {

// The Pipeline for one rig, with own ship's state per frame.
class PipelineAnalyzer : public FrameAnalyzer {
 public:
  PipelineAnalyzer(const StereoRig& rig, std::unique_ptr<HullPointTracker> hull,
                   std::unique_ptr<OwnShipSource> own_ship, std::string rig_path)
      : pipeline_(rig, std::move(hull)),
        own_ship_(std::move(own_ship)),
        image_size_(rig.camera(Side::kLeft).intrinsics.width_px,
                    rig.camera(Side::kLeft).intrinsics.height_px),
        rig_path_(std::move(rig_path)) {
    LOOKOUT_CHECK(own_ship_ != nullptr) << "PipelineAnalyzer: no own-ship source";
    SetOptions(std::make_shared<const PipelineOptions>());
  }

  FrameResult Analyze(const StereoFrame& frame) override {
    CheckImageSize(frame);
    // Read once: a swap while this frame runs takes effect with the next one.
    const std::shared_ptr<const PipelineOptions> options = this->options();
    return pipeline_.ProcessFrame(frame, own_ship_->At(frame), *options);
  }
  void Reset() override { pipeline_.Reset(); }
  int AcquireManualTarget(const Eigen::Vector2d& left_px) override {
    return pipeline_.AcquireManualTarget(left_px);
  }
  void CancelTarget(int id) override { pipeline_.CancelTarget(id); }
  void CancelAllTargets() override { pipeline_.CancelAllTargets(); }
  bool ApplyAlertCommand(const AlertCommand& command) override {
    return pipeline_.ApplyAlertCommand(command);
  }
  std::optional<AlertSnapshot> CurrentAlerts() const override { return pipeline_.CurrentAlerts(); }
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
  std::unique_ptr<OwnShipSource> own_ship_;
  cv::Size image_size_;
  std::string rig_path_;
};

}  // namespace

std::unique_ptr<FrameAnalyzer> MakePipelineAnalyzer(const StereoRig& rig,
                                                    std::unique_ptr<HullPointTracker> hull,
                                                    std::unique_ptr<OwnShipSource> own_ship,
                                                    const std::string& rig_path) {
  return std::make_unique<PipelineAnalyzer>(rig, std::move(hull), std::move(own_ship), rig_path);
}

void CheckRigFitsRecording(const StereoRig& rig, const std::string& rig_path,
                           const RecordingReader& recording) {
  const RecordingInfo& info = recording.info();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Intrinsics& k = rig.camera(side).intrinsics;
    LOOKOUT_CHECK(k.width_px == info.width_px && k.height_px == info.height_px)
        << rig_path << ": the " << SideName(side) << " camera is calibrated for " << k.width_px
        << "x" << k.height_px << " px, but " << recording.dir() << " has " << info.width_px << "x"
        << info.height_px << " px images";
  }
}

std::unique_ptr<FrameAnalyzer> MakeRecordingAnalyzer(const RecordingReader& recording,
                                                     const OwnShipSetup& setup,
                                                     const std::string& rig_path) {
  const std::string path = rig_path.empty() ? recording.CalibrationPath() : rig_path;
  const StereoRig rig = LoadRig(path);
  CheckRigFitsRecording(rig, path, recording);
  return MakePipelineAnalyzer(rig, MakeHullPointTracker(rig, path),
                              RecordingOwnShip(recording, setup), path);
}

std::unique_ptr<FrameAnalyzer> MakeLiveAnalyzer(const std::string& rig_path,
                                                const OwnShipSetup& setup,
                                                std::shared_ptr<const NavFeed> nav) {
  const StereoRig rig = LoadRig(rig_path);
  return MakePipelineAnalyzer(rig, MakeHullPointTracker(rig, rig_path),
                              LiveOwnShip(setup, std::move(nav)), rig_path);
}

std::unique_ptr<HullPointTracker> MakeHullPointTracker(const StereoRig& rig,
                                                       const std::string& rig_path) {
  if (rig.hull_points.empty()) return nullptr;
  return std::make_unique<HullPointTracker>(rig,
                                            std::filesystem::path(rig_path).parent_path().string());
}

}  // namespace lookout
