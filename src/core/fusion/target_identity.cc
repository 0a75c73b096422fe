#include "core/fusion/target_identity.h"

namespace lookout {

const char* TargetSourceName(TargetSource source) {
  switch (source) {
    case TargetSource::kAis:
      return "AIS";
    case TargetSource::kFused:
      return "fused";
    case TargetSource::kCamera:
      break;
  }
  return "camera";
}

}  // namespace lookout
