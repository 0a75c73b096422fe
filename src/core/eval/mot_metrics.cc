#include "core/eval/mot_metrics.h"

#include "core/util/assignment.h"
#include "core/util/check.h"

#include <cmath>
#include <limits>
#include <map>

namespace lookout {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void CheckFrame(const MotFrame& frame, size_t index) {
  LOOKOUT_CHECK(frame.distance_m.rows() == static_cast<Eigen::Index>(frame.truth_ids.size()) &&
                frame.distance_m.cols() == static_cast<Eigen::Index>(frame.hypothesis_ids.size()))
      << "MOT frame " << index << ": distances are " << frame.distance_m.rows() << "x"
      << frame.distance_m.cols() << " for " << frame.truth_ids.size() << " truths and "
      << frame.hypothesis_ids.size() << " hypotheses";
}

int IndexOf(const std::vector<int>& ids, int id) {
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] == id) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

ClearMot ComputeClearMot(const std::vector<MotFrame>& frames) {
  ClearMot out;
  std::map<int, int> previous;    // truth -> hypothesis in the previous frame (M_{t-1})
  std::map<int, int> last_known;  // truth -> hypothesis in the last frame it had one
  for (size_t f = 0; f < frames.size(); ++f) {
    const MotFrame& frame = frames[f];
    CheckFrame(frame, f);
    const size_t nt = frame.truth_ids.size(), nh = frame.hypothesis_ids.size();
    std::vector<int> hyp_of_truth(nt, -1);
    std::vector<bool> hyp_taken(nh, false);
    // (1) Correspondences kept from the previous frame.
    for (size_t i = 0; i < nt; ++i) {
      const auto kept = previous.find(frame.truth_ids[i]);
      if (kept == previous.end()) continue;
      const int j = IndexOf(frame.hypothesis_ids, kept->second);
      if (j >= 0 && std::isfinite(frame.distance_m(i, j))) {
        hyp_of_truth[i] = j;
        hyp_taken[j] = true;
      }
    }
    // (2) The rest by the Hungarian method over the pairs within the threshold.
    std::vector<int> free_truth, free_hyp;
    for (size_t i = 0; i < nt; ++i) {
      if (hyp_of_truth[i] < 0) free_truth.push_back(static_cast<int>(i));
    }
    for (size_t j = 0; j < nh; ++j) {
      if (!hyp_taken[j]) free_hyp.push_back(static_cast<int>(j));
    }
    Eigen::MatrixXd cost(free_truth.size(), free_hyp.size());
    for (size_t a = 0; a < free_truth.size(); ++a) {
      for (size_t b = 0; b < free_hyp.size(); ++b) {
        cost(a, b) = frame.distance_m(free_truth[a], free_hyp[b]);
      }
    }
    const std::vector<int> paired = GatedMinCostAssignment(cost);
    previous.clear();
    for (size_t a = 0; a < free_truth.size(); ++a) {
      if (paired[a] < 0) continue;
      const int i = free_truth[a], j = free_hyp[paired[a]];
      hyp_of_truth[i] = j;
      // (3) A new correspondence that contradicts the last one is a mismatch.
      const auto last = last_known.find(frame.truth_ids[i]);
      if (last != last_known.end() && last->second != frame.hypothesis_ids[j]) {
        ++out.switches;
        out.switch_events.push_back({f, frame.truth_ids[i], last->second, frame.hypothesis_ids[j]});
      }
    }
    // (4) The frame's counts.
    int matches = 0;
    for (size_t i = 0; i < nt; ++i) {
      const int j = hyp_of_truth[i];
      if (j < 0) continue;
      ++matches;
      out.distance_sum_m += frame.distance_m(i, j);
      previous[frame.truth_ids[i]] = frame.hypothesis_ids[j];
      last_known[frame.truth_ids[i]] = frame.hypothesis_ids[j];
    }
    out.truth += static_cast<int>(nt);
    out.matches += matches;
    out.misses += static_cast<int>(nt) - matches;
    out.false_positives += static_cast<int>(nh) - matches;
  }
  out.mota =
      out.truth > 0
          ? 1.0 - static_cast<double>(out.misses + out.false_positives + out.switches) / out.truth
          : kNan;
  out.motp_m = out.matches > 0 ? out.distance_sum_m / out.matches : kNan;
  return out;
}

IdentityScores ComputeIdentityScores(const std::vector<MotFrame>& frames) {
  IdentityScores out;
  std::map<int, int> truth_index, hyp_index;  // identity -> dense index
  for (size_t f = 0; f < frames.size(); ++f) {
    CheckFrame(frames[f], f);
    for (int id : frames[f].truth_ids) truth_index.emplace(id, 0);
    for (int id : frames[f].hypothesis_ids) hyp_index.emplace(id, 0);
    out.truth += static_cast<int>(frames[f].truth_ids.size());
    out.hypotheses += static_cast<int>(frames[f].hypothesis_ids.size());
  }
  std::vector<int> truth_ids, hyp_ids;
  for (auto& [id, index] : truth_index) {
    index = static_cast<int>(truth_ids.size());
    truth_ids.push_back(id);
  }
  for (auto& [id, index] : hyp_index) {
    index = static_cast<int>(hyp_ids.size());
    hyp_ids.push_back(id);
  }
  // Frames in which each pair is within the threshold.
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(truth_ids.size(), hyp_ids.size());
  for (const MotFrame& frame : frames) {
    for (size_t i = 0; i < frame.truth_ids.size(); ++i) {
      for (size_t j = 0; j < frame.hypothesis_ids.size(); ++j) {
        if (std::isfinite(frame.distance_m(i, j))) {
          overlap(truth_index[frame.truth_ids[i]], hyp_index[frame.hypothesis_ids[j]]) += 1.0;
        }
      }
    }
  }
  // Maximising Σ overlap is minimising Ristani's Σ (IDFN + IDFP): with every identity's frames
  // fixed, each frame of an assigned pair within the threshold removes one of each. A pair
  // with no overlap is as good as none, so the square (T+H)x(H+T) form with its
  // "unassigned" nodes reduces to this rectangle.
  const std::vector<int> hyp_of_truth = MinCostAssignment(-overlap);
  for (size_t i = 0; i < hyp_of_truth.size(); ++i) {
    if (hyp_of_truth[i] < 0 || overlap(i, hyp_of_truth[i]) <= 0.0) continue;
    out.idtp += static_cast<int>(overlap(i, hyp_of_truth[i]));
    out.assignment.emplace_back(truth_ids[i], hyp_ids[hyp_of_truth[i]]);
  }
  out.idfn = out.truth - out.idtp;
  out.idfp = out.hypotheses - out.idtp;
  out.idp = out.hypotheses > 0 ? static_cast<double>(out.idtp) / out.hypotheses : kNan;
  out.idr = out.truth > 0 ? static_cast<double>(out.idtp) / out.truth : kNan;
  out.idf1 = out.truth + out.hypotheses > 0
                 ? 2.0 * out.idtp / static_cast<double>(out.truth + out.hypotheses)
                 : kNan;
  return out;
}

}  // namespace lookout
