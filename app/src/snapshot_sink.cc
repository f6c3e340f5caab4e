#include "snapshot_sink.h"

#include <chrono>

namespace liftsim::app {

SnapshotSink::SnapshotSink(Consumer consume)
    : consume_(std::move(consume)),
      ring_(std::make_unique<Ring>()),
      current_(std::make_unique<Snapshot>()) {}

SnapshotSink::~SnapshotSink() {
  Stop();
}

void SnapshotSink::Start() {
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_acquire)) {
      Drain();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    Drain();
  });
}

void SnapshotSink::Stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

void SnapshotSink::Drain() {
  while (ring_->TryPop(current_.get())) {
    consume_(*current_);
    consumed_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace liftsim::app
