#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace lookout {

// Thrown for bad arguments, bad input files and broken invariants. Never abort: an abort
// takes the bridge display down (GUIDE §6). The message names what is wrong.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {
[[noreturn]] void ThrowCheckFailure(const char* file, int line, const char* condition,
                                    const std::string& message);
}  // namespace internal

}  // namespace lookout

// LOOKOUT_CHECK(cond) << "context";  throws lookout::Error with the streamed message.
#define LOOKOUT_CHECK(condition) \
  if (condition) {               \
  } else                         \
    ::lookout::internal::CheckMessage(__FILE__, __LINE__, #condition).stream()

#define LOOKOUT_CHECK_OP(a, op, b) LOOKOUT_CHECK((a)op(b)) << "(" << (a) << " vs " << (b) << ") "
#define LOOKOUT_CHECK_GT(a, b) LOOKOUT_CHECK_OP(a, >, b)
#define LOOKOUT_CHECK_GE(a, b) LOOKOUT_CHECK_OP(a, >=, b)
#define LOOKOUT_CHECK_LT(a, b) LOOKOUT_CHECK_OP(a, <, b)
#define LOOKOUT_CHECK_LE(a, b) LOOKOUT_CHECK_OP(a, <=, b)
#define LOOKOUT_CHECK_EQ(a, b) LOOKOUT_CHECK_OP(a, ==, b)

namespace lookout::internal {

// Collects a streamed message and throws from its destructor (the LOOKOUT_CHECK idiom).
class CheckMessage {
 public:
  CheckMessage(const char* file, int line, const char* condition)
      : file_(file), line_(line), condition_(condition) {}
  CheckMessage(const CheckMessage&) = delete;
  CheckMessage& operator=(const CheckMessage&) = delete;
  [[noreturn]] ~CheckMessage() noexcept(false) {
    ThrowCheckFailure(file_, line_, condition_, stream_.str());
  }
  std::ostringstream& stream() { return stream_; }

 private:
  const char* file_;
  int line_;
  const char* condition_;
  std::ostringstream stream_;
};

}  // namespace lookout::internal
