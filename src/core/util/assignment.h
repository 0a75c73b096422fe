#pragma once

#include <vector>

#include <Eigen/Core>

namespace lookout {

// One-to-one assignment of rows to columns of least total cost (the Hungarian method, Kuhn
// 1955 and Munkres 1957, in the shortest-augmenting-path form with dual potentials: O(n² m)
// for n = min(rows, cols), m = max). Every entry must be finite. When rows <= cols every row
// gets a distinct column; otherwise every column gets a distinct row and the rows left over
// get -1. Returns each row's column. The tracker does not use it (its association is its own),
// so eval's referee shares no code with what it judges; AIS fusion (fusion/) uses it for its
// unique camera-AIS pairs, and eval scores fusion against the truth's MMSIs, not with it.
std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost);

// The same over allowed pairs only: an entry that is not finite (infinity or NaN) forbids
// that pair. Among the assignments that pair the most rows, the one of least total cost; rows
// paired with nothing get -1.
std::vector<int> GatedMinCostAssignment(const Eigen::MatrixXd& cost);

}  // namespace lookout
