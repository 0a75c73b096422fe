#include "core/eval/track_association.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace lookout {
namespace {

// Index of each row's frame in the truth; the rows of another recording are an error.
std::vector<size_t> TruthFrameOfRows(const std::vector<TruthFrame>& truth,
                                     const std::vector<TrackRow>& rows) {
  std::map<int64_t, size_t> by_frame;
  for (size_t i = 0; i < truth.size(); ++i) by_frame[truth[i].frame] = i;
  std::vector<size_t> row_frame(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const auto found = by_frame.find(rows[r].frame);
    if (found == by_frame.end()) {
      throw Error("tracks: frame " + std::to_string(rows[r].frame) + " (track " +
                  std::to_string(rows[r].id) + ") is not in the ground truth, which has " +
                  std::to_string(truth.size()) + " frames: are the tracks from another recording?");
    }
    row_frame[r] = found->second;
  }
  return row_frame;
}

// Rows of one number form one track until the number is absent for a frame or starts
// acquiring again: the tracker dropped it and reused the number.
std::vector<Track> SplitIntoTracks(const std::vector<TrackRow>& rows,
                                   const std::vector<size_t>& row_frame) {
  std::vector<size_t> order(rows.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::tie(rows[a].id, row_frame[a]) < std::tie(rows[b].id, row_frame[b]);
  });
  std::vector<Track> tracks;
  for (size_t k = 0; k < order.size(); ++k) {
    const TrackRow& row = rows[order[k]];
    const bool continues = k > 0 && rows[order[k - 1]].id == row.id &&
                           row_frame[order[k]] == row_frame[order[k - 1]] + 1 &&
                           !(row.state == "acquiring" && rows[order[k - 1]].state != "acquiring");
    if (!continues) tracks.push_back(Track{row.id, {}, -1, 0, 0});
    tracks.back().rows.push_back(order[k]);
    if (row.state == "tracking") ++tracks.back().tracking_frames;
  }
  return tracks;
}

// Gated nearest neighbour in one frame, closest pairs first, one to one.
void MatchFrame(const TruthFrame& frame, const std::vector<TrackRow>& rows,
                const std::vector<size_t>& frame_rows, const AssociationGate& gate,
                std::vector<int>* row_truth) {
  struct Pair {
    double distance_m;
    size_t row;
    int target;
  };
  std::vector<Pair> pairs;
  for (size_t r : frame_rows) {
    for (size_t t = 0; t < frame.targets.size(); ++t) {
      const TruthTarget& target = frame.targets[t];
      const double d =
          std::hypot(rows[r].x_m - target.position_m.x(), rows[r].z_m - target.position_m.z());
      if (d <= gate.RadiusM(target)) pairs.push_back({d, r, static_cast<int>(t)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return std::tie(a.distance_m, a.row, a.target) < std::tie(b.distance_m, b.row, b.target);
  });
  std::vector<bool> target_taken(frame.targets.size(), false);
  for (const Pair& p : pairs) {
    if ((*row_truth)[p.row] >= 0 || target_taken[p.target]) continue;
    (*row_truth)[p.row] = p.target;
    target_taken[p.target] = true;
  }
}

}  // namespace

void AssociationGate::Check() const {
  LOOKOUT_CHECK(min_m >= 1.0 && min_m <= 10000.0)
      << "gate min_m must be in [1, 10000], got " << min_m;
  LOOKOUT_CHECK(range_share >= 0.0 && range_share <= 1.0)
      << "gate range_share must be in [0, 1], got " << range_share;
  LOOKOUT_CHECK(length_share >= 0.0 && length_share <= 2.0)
      << "gate length_share must be in [0, 2], got " << length_share;
}

double AssociationGate::RadiusM(const TruthTarget& target) const {
  return std::max(min_m, range_share * target.range_m) + length_share * target.length_m;
}

TrackAssociation AssociateTracks(const std::vector<TruthFrame>& truth,
                                 const std::vector<TrackRow>& rows, const AssociationGate& gate) {
  gate.Check();
  TrackAssociation out;
  out.row_frame = TruthFrameOfRows(truth, rows);
  out.tracks = SplitIntoTracks(rows, out.row_frame);
  out.row_track.assign(rows.size(), -1);
  for (size_t k = 0; k < out.tracks.size(); ++k) {
    for (size_t r : out.tracks[k].rows) out.row_track[r] = static_cast<int>(k);
  }

  std::vector<std::vector<size_t>> rows_of_frame(truth.size());
  for (size_t r = 0; r < rows.size(); ++r) rows_of_frame[out.row_frame[r]].push_back(r);
  out.row_truth.assign(rows.size(), -1);
  for (size_t f = 0; f < truth.size(); ++f) {
    MatchFrame(truth[f], rows, rows_of_frame[f], gate, &out.row_truth);
  }

  // Majority vote per track; ties go to the lower target index (deterministic).
  for (Track& track : out.tracks) {
    std::map<int, int> votes;
    for (size_t r : track.rows) {
      if (out.row_truth[r] >= 0) ++votes[out.row_truth[r]];
    }
    for (const auto& [target, count] : votes) {
      if (count > track.matched_frames) {
        track.truth_target = target;
        track.matched_frames = count;
      }
    }
  }
  return out;
}

}  // namespace lookout
