#pragma once
// LatestValue<T>: hands the newest value from one producer thread to one consumer thread without
// a lock (a triple buffer). The producer never waits; the consumer gets the latest value once.

#include <atomic>

namespace gravcomp::control {

template <typename T>
class LatestValue {
 public:
  /// Producer: copies `value` in and makes it the newest.
  void publish(const T& value) noexcept {
    slots_[write_] = value;
    write_ = middle_.exchange(write_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }
  /// Producer: the slot to fill in place, then call commit().
  T& writeSlot() noexcept { return slots_[write_]; }
  void commit() noexcept { write_ = middle_.exchange(write_ | kFresh, std::memory_order_acq_rel) & kIndex; }

  /// Consumer: true and the newest value if one arrived since the last take().
  bool take(T& out) noexcept {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    read_ = middle_.exchange(read_, std::memory_order_acq_rel) & kIndex;
    out = slots_[read_];
    return true;
  }

 private:
  static constexpr int kIndex = 3, kFresh = 4;
  T slots_[3]{};
  int write_ = 0, read_ = 2;        // owned by producer / consumer
  std::atomic<int> middle_{1};      // the slot in between, with the "fresh" bit
};

}  // namespace gravcomp::control
