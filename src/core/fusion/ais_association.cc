#include "core/fusion/ais_association.h"

#include "core/fusion/association_gate.h"
#include "core/util/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace lookout {
namespace {

// A candidate pair broken for longer than this (frames without it as the best pair) starts
// its count again: "a few consistent seconds" means consecutive.
constexpr double kCandidateGapS = 1.0;

}  // namespace

void AisAssociator::Reset() {
  links_.clear();
  residuals_ = {};
  has_time_ = false;
}

void AisAssociator::Release(uint32_t mmsi) {
  for (auto& [id, link] : links_) {
    if (link.fused_mmsi == mmsi) link.fused_mmsi = 0;
  }
}

FusionResult AisAssociator::Update(double time_s, const std::vector<Target>& targets,
                                   std::vector<AisContact> contacts, const FusionOptions& o) {
  if (has_time_ && time_s < last_time_s_) links_.clear();  // a seek: the pairs start over
  const double dt = has_time_ ? std::max(0.0, time_s - last_time_s_) : 0.0;
  last_time_s_ = time_s;
  has_time_ = true;

  // Links of targets dropped, or whose number a new target now carries, go.
  for (auto it = links_.begin(); it != links_.end();) {
    const auto t = std::find_if(targets.begin(), targets.end(),
                                [&](const Target& x) { return x.id == it->first; });
    const bool same = t != targets.end() && t->first_seen_s == it->second.first_seen_s;
    it = same ? std::next(it) : links_.erase(it);
  }
  for (const Target& t : targets) {
    const auto [it, added] = links_.try_emplace(t.id);
    if (added) it->second.first_seen_s = t.first_seen_s;
  }
  if (!o.enabled) links_.clear();

  // Rows: targets past acquisition; columns: contacts placed and not lost.
  std::vector<int> rows, cols;
  for (size_t i = 0; i < targets.size() && o.enabled; ++i) {
    if (targets[i].state != TrackState::kAcquiring) rows.push_back(static_cast<int>(i));
  }
  for (size_t j = 0; j < contacts.size() && o.enabled; ++j) {
    if (contacts[j].placed && !contacts[j].lost) cols.push_back(static_cast<int>(j));
  }
  const int n = static_cast<int>(rows.size()), m = static_cast<int>(cols.size());
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, m, std::numeric_limits<double>::infinity());
  std::vector<GateResult> gates(static_cast<size_t>(n) * m);
  for (int r = 0; r < n; ++r) {
    const Target& t = targets[rows[r]];
    const Link& link = links_[t.id];
    for (int c = 0; c < m; ++c) {
      const AisContact& contact = contacts[cols[c]];
      const GateResult g = GateTargetContact(t, contact, o);
      gates[static_cast<size_t>(r) * m + c] = g;
      const bool held = link.fused_mmsi == contact.mmsi;
      // A lost target coasts: it keeps its contact while in the gate, takes no other.
      if (!g.in_gate || (t.state != TrackState::kTracking && !held)) continue;
      cost(r, c) = held ? o.keep_factor * g.cost() : g.cost();
    }
  }
  const std::vector<int> pair =
      n > 0 && m > 0 ? GatedMinCostAssignment(cost) : std::vector<int>(n, -1);

  // Columns paired with some row this frame: a rival held by another target is explained.
  std::vector<bool> column_paired(m, false);
  for (int r = 0; r < n; ++r) {
    if (pair[r] >= 0) column_paired[pair[r]] = true;
  }
  std::vector<bool> ambiguous(n, false);
  for (int r = 0; r < n; ++r) {
    const Target& t = targets[rows[r]];
    Link& link = links_[t.id];
    uint32_t paired = pair[r] >= 0 ? contacts[cols[pair[r]]].mmsi : 0;
    if (paired != 0) {
      // The closest free rival in the gate, against the pair's own (unscaled) cost.
      const double own = gates[static_cast<size_t>(r) * m + pair[r]].cost();
      double margin = INFINITY;
      for (int c = 0; c < m; ++c) {
        const GateResult& g = gates[static_cast<size_t>(r) * m + c];
        if (c != pair[r] && !column_paired[c] && g.in_gate)
          margin = std::min(margin, g.cost() - own);
      }
      ambiguous[r] = margin < o.ambiguity_margin;
      // A new pair must stand out; a held one goes once the rival is the better one (the
      // merged target lies nearer the other ship): better none than maybe wrong. Between the
      // two the association stays, so noise does not drop it frame by frame.
      const bool held = paired == link.fused_mmsi;
      if (held ? margin < 0.0 : ambiguous[r]) {
        if (held) link.fused_mmsi = 0;
        paired = 0;
      }
    }
    if (link.fused_mmsi != 0) {
      const bool usable = std::any_of(cols.begin(), cols.end(),
                                      [&](int j) { return contacts[j].mmsi == link.fused_mmsi; });
      if (!usable) {
        link.fused_mmsi = 0;  // lost or gone from the AIS picture: at once
      } else if (paired == link.fused_mmsi) {
        link.unpaired_s = 0.0;
      } else if ((link.unpaired_s += dt) >= o.dissociate_after_s) {
        link.fused_mmsi = 0;
      }
    }
    if (paired == 0 || paired == link.fused_mmsi) {
      link.candidate_mmsi = 0;
      continue;
    }
    if (link.candidate_mmsi == paired && time_s - link.candidate_last_s <= kCandidateGapS) {
      link.candidate_s += time_s - link.candidate_last_s;
    } else {
      link.candidate_mmsi = paired;
      link.candidate_s = 0.0;
    }
    link.candidate_last_s = time_s;
    if (link.candidate_s >= o.associate_after_s - 1e-9) {
      Release(paired);
      link.fused_mmsi = paired;
      link.fused_since_s = time_s;
      link.unpaired_s = 0.0;
      link.candidate_mmsi = 0;
    }
  }

  FusionResult out;
  for (size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    TargetIdentity id;
    id.target_id = t.id;
    const auto r = std::find(rows.begin(), rows.end(), static_cast<int>(i)) - rows.begin();
    id.ambiguous = r < n && ambiguous[r];
    const auto link = links_.find(t.id);
    if (link != links_.end()) id.candidate_mmsi = link->second.candidate_mmsi;
    if (link != links_.end() && link->second.fused_mmsi != 0) {
      id.source = TargetSource::kFused;
      id.mmsi = link->second.fused_mmsi;
      id.fused_since_s = link->second.fused_since_s;
      for (int c = 0; c < m; ++c) {
        AisContact& contact = contacts[cols[c]];
        if (contact.mmsi != id.mmsi) continue;
        contact.fused_target = t.id;
        id.name = contact.name;
        if (r < n && pair[r] == c) {
          const GateResult& g = gates[static_cast<size_t>(r) * m + c];
          id.range_residual_pct = g.range_residual_pct;
          id.bearing_residual_deg = g.bearing_residual_deg;
          if (t.state == TrackState::kTracking) {
            residuals_.range_pct.Add(g.range_residual_pct);
            residuals_.bearing_deg.Add(g.bearing_residual_deg);
          }
        }
      }
    }
    out.identities.push_back(std::move(id));
  }
  out.contacts = std::move(contacts);
  return out;
}

}  // namespace lookout
