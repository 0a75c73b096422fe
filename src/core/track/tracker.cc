#include "core/track/tracker.h"

#include "core/track/tracker_state.h"

namespace lookout {

const char* TrackStateName(TrackState state) {
  switch (state) {
    case TrackState::kAcquiring:
      return "acquiring";
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kLost:
      return "lost";
  }
  return "?";
}

Tracker::Tracker(double focal_px, double baseline_m) : state_(std::make_unique<State>()) {
  state_->focal_px = focal_px;
  state_->baseline_m = baseline_m;
}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

void Tracker::Reset() {
  const double f = state_->focal_px, b = state_->baseline_m;
  state_ = std::make_unique<State>();
  state_->focal_px = f;
  state_->baseline_m = b;
}

const std::vector<Target>& Tracker::targets() const { return state_->published; }

TrackerOutput Tracker::Update(const TrackerInput& input, const TrackerOptions& options) {
  options.Check();
  State& s = *state_;
  const double dt = s.started ? input.time_s - s.time_s : 0.0;
  s.started = true;
  s.time_s = input.time_s;
  s.FollowOwnShip(input, dt, options);
  static const std::vector<MeasuredPoint> kNoPoints;
  std::vector<FrameCluster> frame_clusters =
      ClusterPoints(input.points ? *input.points : kNoPoints, s.focal_px, options.cluster);
  s.clusters.Update(&frame_clusters, input.time_s, options);

  std::vector<int> candidates;
  const auto& tracks = s.clusters.tracks();
  for (int i = 0; i < static_cast<int>(tracks.size()); ++i) {
    if (tracks[i].hit && tracks[i].confirmed && tracks[i].target_id != kSuppressed)
      candidates.push_back(i);
  }
  std::vector<ShipMeasurement> ships;
  for (auto& group : GroupIntoShips(tracks, candidates, s.focal_px, s.baseline_m, options)) {
    ships.push_back({std::move(group), -1, static_cast<int>(ships.size())});
  }
  s.AssignShips(&ships, options);
  s.UpdateTargets(ships, options);
  s.MergeMovingAsOne(options);
  if (input.manual) s.ApplyManual(*input.manual, options);
  s.Publish(input, options);

  TrackerOutput out;
  out.clusters.reserve(frame_clusters.size());
  for (const FrameCluster& fc : frame_clusters) out.clusters.push_back(fc.cluster);
  out.targets = s.published;
  return out;
}

int Tracker::StartManualTarget(double time_s, const Eigen::Vector2d& xz_m) {
  State& s = *state_;
  const int index = s.NewTarget(time_s, xz_m, TargetOrigin::kManual, TrackerOptions{});
  if (index < 0) return 0;
  s.targets[index].updates = 1;
  s.targets[index].out.time_s = time_s;
  return s.targets[index].out.id;
}

bool Tracker::MakeManual(int id) {
  for (TargetTrack& t : state_->targets) {
    if (t.out.id == id) {
      t.out.origin = TargetOrigin::kManual;
      return true;
    }
  }
  return false;
}

void Tracker::Cancel(int id) {
  State& s = *state_;
  for (TargetTrack& t : s.targets) {
    if (t.out.id != id) continue;
    s.numbers.Release(id);
    s.pairs.Remove(id);
    // Its clusters must not start a new target at once: the officer cancelled it.
    for (ClusterTrack& c : s.clusters.tracks()) {
      if (c.target_id == id) c.target_id = kSuppressed;
    }
    t.out.id = 0;
  }
  s.targets.erase(std::remove_if(s.targets.begin(), s.targets.end(),
                                 [](const TargetTrack& t) { return t.out.id == 0; }),
                  s.targets.end());
  s.published.erase(std::remove_if(s.published.begin(), s.published.end(),
                                   [id](const Target& t) { return t.id == id; }),
                    s.published.end());
}

void Tracker::CancelAll() {
  std::vector<int> ids;
  for (const TargetTrack& t : state_->targets) ids.push_back(t.out.id);
  for (int id : ids) Cancel(id);
}

}  // namespace lookout
