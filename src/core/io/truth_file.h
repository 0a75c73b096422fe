#pragma once

#include <string>
#include <vector>

#include "core/geometry/rotation.h"

namespace lookout {

// Own-ship attitude per frame from a recording's truth.jsonl (the simulator's ground truth),
// as the left camera saw it at its capture time. Throws lookout::Error naming the file and
// line when a line is not valid JSON or lacks the fields.
std::vector<Attitude> ReadTruthAttitudes(const std::string& truth_path);

}  // namespace lookout
