// Scenario files (`lookout sim`, the GUI's demo): what the simulator is told to render.

#include "core/sim/scenario.h"

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = lookout::fuzz::Text(data, size);
  lookout::fuzz::AcceptedOrNamed([&] { lookout::ParseScenario(text, "scenario.yaml"); });
  return 0;
}
