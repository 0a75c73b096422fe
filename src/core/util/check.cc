#include "core/util/check.h"

namespace lookout::internal {

void ThrowCheckFailure(const char* file, int line, const char* condition,
                       const std::string& message) {
  // A message written for the user stands alone; a bare check is a programming error, and
  // then where it failed is what a developer needs.
  if (!message.empty()) throw Error(message);
  std::ostringstream out;
  out << "internal check failed: " << condition << " at " << file << ":" << line;
  throw Error(out.str());
}

}  // namespace lookout::internal
