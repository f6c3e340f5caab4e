#pragma once
// An OutputSink whose snapshots are consumed on a thread of its own: the loop thread only pushes
// into a fixed-capacity ring (never blocks); the consumer thread pops and calls `consume`.

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/spsc_ring.h"

namespace liftsim::app {

class SnapshotSink final : public OutputSink {
 public:
  using Ring = SpscRing<Snapshot, 1024>;
  using Consumer = std::function<void(const Snapshot&)>;

  explicit SnapshotSink(Consumer consume);
  ~SnapshotSink() override;  // Stop()
  SnapshotSink(const SnapshotSink&) = delete;
  SnapshotSink& operator=(const SnapshotSink&) = delete;

  bool Publish(const Snapshot& snapshot) noexcept override { return ring_->TryPush(snapshot); }

  void Start();
  // Consumes what is left in the ring, then joins the thread.
  void Stop();

  std::uint64_t consumed() const noexcept { return consumed_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const noexcept { return ring_->overflow_count(); }

 private:
  void Drain();

  Consumer consume_;
  std::unique_ptr<Ring> ring_;         // about 2 MB: on the heap
  std::unique_ptr<Snapshot> current_;  // consumer thread only
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> consumed_{0};
  std::thread thread_;
};

}  // namespace liftsim::app
