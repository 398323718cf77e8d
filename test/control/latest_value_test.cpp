// LatestValue hands whole values across threads: never torn, never older than one already seen.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "gravcomp/control/latest_value.hpp"

namespace {
struct Pair {
  long a = 0, b = 0;  // always written equal
  char padding[200] = {};
};

TEST(LatestValue, ConsumerSeesWholeIncreasingValues) {
  gravcomp::control::LatestValue<Pair> box;
  constexpr long kCount = 200000;
  std::atomic<bool> first_taken{false};
  std::thread producer([&] {
    box.publish(Pair{1, 1, {}});
    while (!first_taken) std::this_thread::yield();  // the rest while the consumer is taking
    for (long k = 2; k <= kCount; ++k) box.publish(Pair{k, k, {}});
  });
  long last = 0, seen = 0;
  Pair p;
  while (last < kCount) {
    if (!box.take(p)) continue;
    ASSERT_EQ(p.a, p.b) << "a torn value";
    ASSERT_GT(p.a, last) << "an old value came back";
    last = p.a;
    ++seen;
    first_taken = true;
  }
  producer.join();
  EXPECT_EQ(last, kCount) << "the newest value must arrive";
  EXPECT_GE(seen, 2) << "the first value and the newest, at least: the consumer took while the producer wrote";
  EXPECT_LE(seen, kCount);
  EXPECT_FALSE(box.take(p));  // nothing new after the last one was taken
}
}  // namespace
