#pragma once

#include <deque>
#include <map>
#include <utility>

namespace lookout {

struct TrackerOptions;

// One frame's measured separation of two targets that were both measured in it: the second's
// measured centre less the first's, along the line of sight (their range difference) and
// across it. Within one frame the cameras' vibration and most of the range error are common to
// both, so this is far more precise than either target's own position (group_disparity_sd_px
// against disparity_sd_px).
struct PairSample {
  double time_s = 0.0;
  double along_m = 0.0;
  double across_m = 0.0;
  double gap_m = 0.0;      // between their extents across the line of sight; < 0: they overlap
  double extent_m = 0.0;   // both together, across the line of sight
  bool connected = false;  // their clusters formed one group in the image this frame
};

// What a pair's recent separation says.
struct PairJudgement {
  bool one_ship = false;
  int samples = 0;                                     // in the judged window
  double along_mean_m = 0.0;                           // mean separation along the line of sight
  double along_limit_m = 0.0;                          // the most it may be for one hull
  double along_rate_mps = 0.0, across_rate_mps = 0.0;  // fitted over the whole history
};

// What a hull's aspect lets two of its parts differ in range: |cot| of the aspect times their
// separation across the line of sight, at most a ship's length times |cos| of the aspect.
// Zero while the course is unknown: as if broadside.
struct HullAspect {
  double along_per_across = 0.0;
  double along_max_m = 0.0;
};

// Judges whether two targets are parts of one hull from their separation history (issue 20):
// over the last merge_window_s they were measured together in most frames; their extents
// together fit one ship (gap at most merge_gap_m, extent at most max_ship_length_m); their
// range difference is within group_range_sigmas standard errors of the within-frame range
// error (`pair_range_sd_m`, one frame's sd of the difference) plus a beam and what the hull's
// aspect puts along the line of sight (`aspect`); and the separation neither grows
// nor shrinks (fitted rates within two standard errors plus merge_speed_mps). Bow and stern
// of one hull keep their separation; two ships on one bearing differ in range or drift apart.
PairJudgement JudgePair(const std::deque<PairSample>& history, double time_s,
                        double pair_range_sd_m, const HullAspect& aspect,
                        const TrackerOptions& options);

// Separation histories of target pairs by their numbers (smaller first), kept for
// kPairMemoryS.
class TargetPairs {
 public:
  static constexpr double kPairMemoryS = 10.0;

  // Adds a sample of `b` less `a`; stored under (min, max), its sign turned to match.
  void Add(int id_a, int id_b, PairSample sample);
  // The history of b less a (as added with a < b); null when there is none.
  const std::deque<PairSample>* Find(int id_a, int id_b) const;
  // Drops samples older than kPairMemoryS and pairs left empty.
  void Forget(double time_s);
  // Drops every pair with this target (merged, dropped or cancelled).
  void Remove(int id);
  void Reset() { pairs_.clear(); }

 private:
  std::map<std::pair<int, int>, std::deque<PairSample>> pairs_;
};

}  // namespace lookout
