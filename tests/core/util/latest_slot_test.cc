#include "core/util/latest_slot.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace lookout {
namespace {

using std::chrono::milliseconds;

TEST(LatestSlot, PutReplacesTheUntakenValueAndCountsADrop) {
  LatestSlot<int> slot;
  EXPECT_TRUE(slot.Put(1));
  EXPECT_TRUE(slot.Put(2));
  EXPECT_TRUE(slot.Put(3));
  EXPECT_EQ(slot.dropped(), 2);
  EXPECT_EQ(slot.TakeFor(milliseconds(0)), 3);
  EXPECT_FALSE(slot.TakeFor(milliseconds(0)).has_value());
}

TEST(LatestSlot, PutWhenEmptyWaitsUntilTakenAndDropsNothing) {
  LatestSlot<int> slot;
  ASSERT_TRUE(slot.PutWhenEmpty(1));
  std::thread producer([&slot] {
    for (int i = 2; i <= 50; ++i) ASSERT_TRUE(slot.PutWhenEmpty(i));
  });
  int expected = 1;
  while (expected <= 50) {
    const auto value = slot.TakeFor(milliseconds(2000));
    ASSERT_TRUE(value.has_value());
    EXPECT_EQ(*value, expected++);
  }
  producer.join();
  EXPECT_EQ(slot.dropped(), 0);
}

TEST(LatestSlot, CloseWakesABlockedProducerAndConsumer) {
  LatestSlot<int> slot;
  ASSERT_TRUE(slot.Put(1));
  bool put_result = true;
  std::thread producer([&] { put_result = slot.PutWhenEmpty(2); });
  std::this_thread::sleep_for(milliseconds(20));
  slot.Close();
  producer.join();
  EXPECT_FALSE(put_result);
  EXPECT_TRUE(slot.closed());
  EXPECT_FALSE(slot.TakeFor(milliseconds(1000)).has_value());
  EXPECT_FALSE(slot.Put(3));
}

TEST(LatestSlot, InterruptEndsAWaitingTakeEarly) {
  LatestSlot<int> slot;
  const auto start = std::chrono::steady_clock::now();
  std::thread waker([&slot] {
    std::this_thread::sleep_for(milliseconds(20));
    slot.Interrupt();
  });
  EXPECT_FALSE(slot.TakeFor(milliseconds(10000)).has_value());
  waker.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_FALSE(slot.closed());
}

}  // namespace
}  // namespace lookout
