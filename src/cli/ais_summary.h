#pragma once

#include "core/pipeline/frame_result.h"

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace lookout::cli {

// What AIS fusion did over a run, for `lookout process`: per AIS station the frames it was in
// the picture, lost, and fused (with which camera targets), the share of camera target-frames
// in state tracking that were fused, and the camera-minus-AIS residual statistic.
class AisSummary {
 public:
  void Add(const FrameResult& result);
  // The last identity of a camera target number; null when never seen.
  const TargetIdentity* LastIdentity(int id) const;
  std::string Text(const AisResiduals& residuals) const;
  nlohmann::json Json(const AisResiduals& residuals) const;

 private:
  struct Station {
    std::string name;
    bool class_b = false;
    int64_t frames = 0, lost_frames = 0, fused_frames = 0;
    double first_fused_s = -1.0;
    std::set<int> targets;  // camera target numbers it was fused with
  };
  std::map<uint32_t, Station> stations_;
  int64_t tracking_frames_ = 0, fused_tracking_frames_ = 0;
  std::map<int, TargetIdentity> last_identity_;
};

}  // namespace lookout::cli
