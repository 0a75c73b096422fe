#include "core/track/target_numbers.h"

namespace lookout {

int TargetNumbers::Take() {
  for (int step = 1; step <= kMax; ++step) {
    const int candidate = (last_ + step - 1) % kMax + 1;
    if (!used_[candidate]) {
      used_[candidate] = true;
      last_ = candidate;
      return candidate;
    }
  }
  return 0;
}

bool TargetNumbers::TakeNumber(int number) {
  if (number < 1 || number > kMax || used_[number]) return false;
  used_[number] = true;
  return true;
}

void TargetNumbers::Release(int number) {
  if (number >= 1 && number <= kMax) used_[number] = false;
}

void TargetNumbers::Reset() {
  used_.reset();
  last_ = 0;
}

}  // namespace lookout
