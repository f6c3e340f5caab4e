#pragma once
// DdsWriterThread: the OutputSink that takes the real-time loop's snapshots to DDS. Publish()
// runs on the loop thread and only copies the snapshot into a lock-free SPSC ring (it never
// blocks, allocates or locks; a full ring refuses the snapshot and counts it). The thread this
// object owns pops snapshots and hands them to DdsPublisher::Publish, sleeping briefly whenever
// the ring is empty.
//
// Order of use: construct, register with Executive::AddSink, Start(), run, Executive::Join(),
// then Stop() (it publishes what is left in the ring, then joins).

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>

#include "liftsim/hmi_bridge/dds_publisher.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/spsc_ring.h"

namespace liftsim::hmi_bridge {

class DdsWriterThread final : public OutputSink {
 public:
  static constexpr std::size_t kRingCapacity = 256;
  using Ring = SpscRing<Snapshot, kRingCapacity>;

  // `publisher` must outlive this object. `mode` is reported in SimStatus. `idle_sleep` is how
  // long the thread sleeps when it finds the ring empty (the added latency at worst).
  DdsWriterThread(DdsPublisher& publisher, RunMode mode,
                  std::chrono::microseconds idle_sleep = std::chrono::microseconds(500));
  ~DdsWriterThread() override;  // Stop()
  DdsWriterThread(const DdsWriterThread&) = delete;
  DdsWriterThread& operator=(const DdsWriterThread&) = delete;

  // Loop thread: copies the snapshot into the ring; false (and counted) when the ring is full.
  bool Publish(const Snapshot& snapshot) noexcept override;

  // Starts the thread; throws std::logic_error when it has been started before.
  void Start();
  // Publishes what is left in the ring, then joins. Idempotent; a no-op before Start().
  void Stop();

  // Snapshots published without error / whose publication failed (a DDS write error or an
  // exception from the CDR tap; the first exception's message goes to stderr) / refused by
  // Publish() because the ring was full.
  std::uint64_t written() const noexcept { return written_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const noexcept { return ring_->overflow_count(); }
  // Snapshots waiting in the ring (approximate while both threads run).
  std::size_t pending() const noexcept { return ring_->size(); }

 private:
  void Run() noexcept;
  void PublishCurrent() noexcept;

  DdsPublisher& publisher_;
  RunMode mode_;
  std::chrono::microseconds idle_sleep_;
  std::unique_ptr<Ring> ring_;             // ~1 MB: on the heap
  std::unique_ptr<Snapshot> current_;  // the snapshot being published (writer thread only)
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> failed_{0};
  bool started_ = false;
  std::thread thread_;
};

}  // namespace liftsim::hmi_bridge
