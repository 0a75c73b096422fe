#pragma once

#include <bitset>

namespace lookout {

// Target numbers 1..99 as NMEA TTM carries them. A number stays with its target while it
// lives; numbers are handed out in turn after the last one issued, so a dropped target's
// number is not reused at once (an officer who has just seen "7 lost" should not see a new
// 7 appear elsewhere) but only when the others ahead of it are taken.
class TargetNumbers {
 public:
  static constexpr int kMax = 99;

  // A free number, or 0 when all 99 are in use.
  int Take();
  // Takes a specific free number (restoring a session); false when it is in use or invalid.
  bool TakeNumber(int number);
  void Release(int number);
  int in_use() const { return static_cast<int>(used_.count()); }
  void Reset();

 private:
  std::bitset<kMax + 1> used_;
  int last_ = 0;
};

}  // namespace lookout
