#pragma once

#include "core/fusion/ais_contact.h"
#include "core/fusion/fusion_options.h"
#include "core/fusion/target_identity.h"
#include "core/track/target.h"

#include <cstdint>
#include <map>
#include <vector>

namespace lookout {

// One frame's fused picture.
struct FusionResult {
  std::vector<AisContact> contacts;        // every AIS contact, with fused_target set
  std::vector<TargetIdentity> identities;  // one per camera target, in the targets' order
};

// Associates camera targets with AIS contacts frame by frame (issue 18 item 8): each camera
// target with at most one contact and each contact with at most one target. Per frame the
// pairs within the gate (GateTargetContact) are assigned one to one by the Hungarian method
// (util's GatedMinCostAssignment: the most pairs, then the least total distance), the pairs
// already associated at keep_factor of their cost. A target is associated once the same
// contact was its pair for associate_after_s, and dissociated once it was not for
// dissociate_after_s, at once when the contact is lost or gone; a target taking a contact
// releases it from the target that held it. Only targets in state tracking start an
// association (an acquiring one has no settled position, a lost one coasts); a lost target
// keeps its contact while in the gate. A target whose gate holds a free rival contact within
// ambiguity_margin of its pair (two ships moving as one, merged by the tracker into one target
// between them) is ambiguous: not associated, and let go at once when the rival is the better
// pair. Frames' clock; a step back in time starts over.
class AisAssociator {
 public:
  FusionResult Update(double time_s, const std::vector<Target>& targets,
                      std::vector<AisContact> contacts, const FusionOptions& options);
  // Residuals of the fused pairs since the start or the last Reset().
  const AisResiduals& residuals() const { return residuals_; }
  void Reset();

 private:
  // What is known about one camera target's partner.
  struct Link {
    double first_seen_s = 0.0;  // tells a reused target number from the same target
    uint32_t fused_mmsi = 0;
    double fused_since_s = 0.0;
    double unpaired_s = 0.0;  // how long the fused contact has not been its pair
    uint32_t candidate_mmsi = 0;
    double candidate_s = 0.0;  // how long the candidate has been its pair
    double candidate_last_s = 0.0;
  };
  void Release(uint32_t mmsi);

  std::map<int, Link> links_;  // by target number
  AisResiduals residuals_;
  double last_time_s_ = 0.0;
  bool has_time_ = false;
};

}  // namespace lookout
