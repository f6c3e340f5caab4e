#pragma once
// Fixed-capacity, lock-free, single-producer single-consumer ring. It is the only way threads
// exchange data with the real-time loop: the producer never waits, a full ring drops the new item
// and counts it (overflows are counted, never waited on).

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <type_traits>

namespace liftsim {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                "Capacity must be a power of two");
  // Items are copied in and out of their slots; the copy must not allocate or throw. Plain values
  // of fixed size (including Eigen's fixed-size matrices, whose copies are not marked noexcept
  // but never throw) qualify.
  static_assert(std::is_copy_assignable_v<T>, "items are copied in and out of the ring");

 public:
  static constexpr std::size_t kCapacity = Capacity;

  // Producer side. Returns false (and counts an overflow) when the ring is full.
  bool TryPush(const T& item) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    const std::uint64_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail >= Capacity) {
      overflows_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[head & (Capacity - 1)] = item;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when the ring is empty.
  bool TryPop(T* item) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (tail == head) return false;
    *item = slots_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Approximate (exact when called from either side while the other is idle).
  std::size_t size() const noexcept {
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) -
                                    tail_.load(std::memory_order_acquire));
  }
  bool empty() const noexcept { return size() == 0; }
  std::uint64_t overflow_count() const noexcept {
    return overflows_.load(std::memory_order_relaxed);
  }
  std::uint64_t pushed_count() const noexcept { return head_.load(std::memory_order_acquire); }

 private:
  // Head and tail on their own cache lines so producer and consumer do not false-share.
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  alignas(64) std::atomic<std::uint64_t> overflows_{0};
  alignas(64) std::array<T, Capacity> slots_{};
};

}  // namespace liftsim
