#pragma once

#include "core/io/track_csv.h"
#include "core/io/truth_file.h"

#include <vector>

namespace lookout {

// How close a track must be to a truth target to be on it, in the world's (x, z).
struct AssociationGate {
  // Floor: the distance between the hull's waterline centre (the truth) and the mean of its
  // visible edges (what a tracker measures) on small, near targets.
  double min_m = 60.0;  // 1..10000
  // Growth with range. The single-frame stereo range error grows as range² (Eq. 4-12:
  // ΔZ ≈ εZ²/L_B), i.e. its share of the range grows linearly: on the dissertation's rig
  // with 0.1 px matching error it is 1.4 % at 1 km, 2.8 % at 2 km, 4.1 % at 3 km. 8 % holds
  // twice the raw error at the 3 km scoring limit, and a filtered track is better still;
  // below ~750 m the floor takes over.
  double range_share = 0.08;  // 0..1
  // Plus this share of the target's length: the visible edges can be anywhere on the hull.
  double length_share = 0.5;  // 0..2
  void Check() const;

  double RadiusM(const TruthTarget& target) const;
};

// One track: the rows of one target number from its acquisition to its drop. Target numbers
// are reused after a drop, so one number can be several tracks.
struct Track {
  int id = 0;
  std::vector<size_t> rows;  // into the rows, in frame order
  int truth_target = -1;     // the truth target it matched in most frames; -1: none
  int matched_frames = 0;    // frames in which it matched that target
  int tracking_frames = 0;   // rows in state tracking
};

struct TrackAssociation {
  std::vector<Track> tracks;
  std::vector<int> row_track;     // per row: index into tracks
  std::vector<int> row_truth;     // per row: index into truth[frame].targets it matched; -1 none
  std::vector<size_t> row_frame;  // per row: index into the truth frames
};

// Splits the rows into tracks and matches them to the truth: in each frame, gated nearest
// neighbour on (x, z), one row per target and one target per row, closest pairs first; then
// each track is assigned the target it matched in most frames. Every row's frame must be in
// the truth (throws lookout::Error naming the frame otherwise).
TrackAssociation AssociateTracks(const std::vector<TruthFrame>& truth,
                                 const std::vector<TrackRow>& rows, const AssociationGate& gate);

}  // namespace lookout
