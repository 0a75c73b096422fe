#include "cli/ais_summary.h"

#include <cstdio>
#include <sstream>

namespace lookout::cli {

void AisSummary::Add(const FrameResult& r) {
  for (const AisContact& c : r.ais) {
    Station& s = stations_[c.mmsi];
    if (!c.name.empty()) s.name = c.name;
    s.class_b = c.class_b;
    ++s.frames;
    if (c.lost) ++s.lost_frames;
    if (c.fused_target != 0) {
      ++s.fused_frames;
      s.targets.insert(c.fused_target);
      if (s.first_fused_s < 0.0) s.first_fused_s = r.time_s;
    }
  }
  for (size_t i = 0; i < r.targets.size() && i < r.identities.size(); ++i) {
    last_identity_[r.identities[i].target_id] = r.identities[i];
    if (r.targets[i].state != TrackState::kTracking) continue;
    ++tracking_frames_;
    if (r.identities[i].source == TargetSource::kFused) ++fused_tracking_frames_;
  }
}

const TargetIdentity* AisSummary::LastIdentity(int id) const {
  const auto it = last_identity_.find(id);
  return it == last_identity_.end() ? nullptr : &it->second;
}

std::string AisSummary::Text(const AisResiduals& residuals) const {
  std::ostringstream text;
  text << "  AIS: " << stations_.size() << " stations; camera targets fused in "
       << fused_tracking_frames_ << " of " << tracking_frames_ << " target-frames in tracking\n";
  char line[200];
  for (const auto& [mmsi, s] : stations_) {
    std::string with;
    for (int id : s.targets) with += (with.empty() ? "" : ",") + std::to_string(id);
    std::snprintf(line, sizeof(line),
                  "    %09u  %-20s  class %s  %5lld frames (lost %lld), fused in %lld%s%s", mmsi,
                  s.name.c_str(), s.class_b ? "B" : "A", static_cast<long long>(s.frames),
                  static_cast<long long>(s.lost_frames), static_cast<long long>(s.fused_frames),
                  with.empty() ? "" : " with target ", with.c_str());
    text << line;
    if (s.first_fused_s >= 0.0) {
      std::snprintf(line, sizeof(line), " from %.1f s", s.first_fused_s);
      text << line;
    }
    text << "\n";
  }
  std::snprintf(line, sizeof(line),
                "  camera minus AIS (fused, tracking; %ld samples): range %+.2f %% (s.d. %.2f %%), "
                "bearing %+.3f deg (s.d. %.3f deg)\n",
                residuals.range_pct.count, residuals.range_pct.mean, residuals.range_pct.sd(),
                residuals.bearing_deg.mean, residuals.bearing_deg.sd());
  text << line;
  return text.str();
}

nlohmann::json AisSummary::Json(const AisResiduals& residuals) const {
  nlohmann::json stations = nlohmann::json::array();
  for (const auto& [mmsi, s] : stations_) {
    stations.push_back({{"mmsi", mmsi},
                        {"name", s.name},
                        {"class", s.class_b ? "B" : "A"},
                        {"frames", s.frames},
                        {"lost_frames", s.lost_frames},
                        {"fused_frames", s.fused_frames},
                        {"fused_targets", s.targets},
                        {"first_fused_s", s.first_fused_s >= 0.0 ? nlohmann::json(s.first_fused_s)
                                                                 : nlohmann::json()}});
  }
  const auto stat = [](const RunningStat& r) {
    return nlohmann::json{{"count", r.count}, {"mean", r.mean}, {"sd", r.sd()}};
  };
  return {
      {"stations", stations},
      {"tracking_target_frames", tracking_frames_},
      {"fused_target_frames", fused_tracking_frames_},
      {"residuals",
       {{"range_pct", stat(residuals.range_pct)}, {"bearing_deg", stat(residuals.bearing_deg)}}}};
}

}  // namespace lookout::cli
