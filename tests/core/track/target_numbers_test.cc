#include "core/track/target_numbers.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

TEST(TargetNumbers, IssuesInTurnAndDoesNotReuseAtOnce) {
  TargetNumbers n;
  EXPECT_EQ(n.Take(), 1);
  EXPECT_EQ(n.Take(), 2);
  EXPECT_EQ(n.Take(), 3);
  n.Release(2);
  EXPECT_EQ(n.Take(), 4);  // 2 is free but not handed out again straight away
}

TEST(TargetNumbers, WrapsAfter99AndReusesFreedNumbers) {
  TargetNumbers n;
  for (int i = 1; i <= 99; ++i) ASSERT_EQ(n.Take(), i);
  EXPECT_EQ(n.Take(), 0);  // all in use
  n.Release(42);
  n.Release(7);
  EXPECT_EQ(n.Take(), 7);  // after 99 comes 1.., the first free one is 7
  EXPECT_EQ(n.Take(), 42);
  EXPECT_EQ(n.Take(), 0);
}

TEST(TargetNumbers, TakeNumberOnlyWhenFree) {
  TargetNumbers n;
  EXPECT_TRUE(n.TakeNumber(50));
  EXPECT_FALSE(n.TakeNumber(50));
  EXPECT_FALSE(n.TakeNumber(0));
  EXPECT_FALSE(n.TakeNumber(100));
  EXPECT_EQ(n.in_use(), 1);
}

}  // namespace
}  // namespace lookout
