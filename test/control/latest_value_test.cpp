// LatestValue hands whole values across threads: never torn, never older than one already seen.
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
  std::thread producer([&] {
    for (long k = 1; k <= kCount; ++k) box.publish(Pair{k, k, {}});
  });
  long last = 0, seen = 0;
  Pair p;
  while (last < kCount) {
    if (!box.take(p)) continue;
    ASSERT_EQ(p.a, p.b) << "a torn value";
    ASSERT_GT(p.a, last) << "an old value came back";
    last = p.a;
    ++seen;
  }
  producer.join();
  EXPECT_EQ(last, kCount) << "the newest value must arrive";
  EXPECT_LE(seen, kCount);
  EXPECT_FALSE(box.take(p));  // nothing new after the last one was taken
}
}  // namespace
