#pragma once

// Shared by the fuzz harnesses (tests/fuzz/README.md). Each harness defines
// LLVMFuzzerTestOneInput; built with LOOKOUT_FUZZ it runs under libFuzzer, otherwise
// fuzz_replay_main.cc runs it over its seeds and kept findings as a test.

#include "core/util/check.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace lookout::fuzz {

inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A parser's contract with outside input: it returns, or it throws lookout::Error with a message
// naming what was wrong. Any other exception escapes to the fuzzer as a finding. Returns
// whether `parse` accepted the input.
template <typename Parse>
bool AcceptedOrNamed(Parse&& parse) {
  try {
    parse();
    return true;
  } catch (const Error& e) {
    if (std::string_view(e.what()).empty()) {
      std::fprintf(stderr, "rejected without a message\n");
      std::abort();
    }
    return false;
  }
}

// An invariant of what a parser returned: aborts, a finding for libFuzzer, when it fails.
#define LOOKOUT_FUZZ_EXPECT(condition)                                                       \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)

}  // namespace lookout::fuzz
