#include "core/util/check.h"

namespace lookout::internal {

void ThrowCheckFailure(const char* file, int line, const char* condition,
                       const std::string& message) {
  std::ostringstream out;
  if (!message.empty()) {
    out << message;
  } else {
    out << "check failed: " << condition;
  }
  // Where in the code is useful to developers, not to the officer: keep it last.
  out << " [" << file << ":" << line << "]";
  throw Error(out.str());
}

}  // namespace lookout::internal
