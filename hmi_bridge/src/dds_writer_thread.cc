#include "liftsim/hmi_bridge/dds_writer_thread.h"

#include <cstdio>
#include <exception>
#include <stdexcept>

namespace liftsim::hmi_bridge {

DdsWriterThread::DdsWriterThread(DdsPublisher& publisher, RunMode mode,
                                 std::chrono::microseconds idle_sleep)
    : publisher_(publisher),
      mode_(mode),
      idle_sleep_(idle_sleep),
      ring_(std::make_unique<Ring>()),
      current_(std::make_unique<Snapshot>()) {}

DdsWriterThread::~DdsWriterThread() {
  Stop();
}

bool DdsWriterThread::Publish(const Snapshot& snapshot) noexcept {
  return ring_->TryPush(snapshot);
}

void DdsWriterThread::Start() {
  if (started_) throw std::logic_error("DdsWriterThread::Start() called twice");
  started_ = true;
  thread_ = std::thread([this] { Run(); });
}

void DdsWriterThread::Stop() {
  if (!thread_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  thread_.join();
}

void DdsWriterThread::Run() noexcept {
  for (;;) {
    // Read the flag before draining: once it is seen set, one more full drain follows.
    const bool stopping = stop_.load(std::memory_order_acquire);
    while (ring_->TryPop(current_.get()))
      PublishCurrent();
    if (stopping) return;
    std::this_thread::sleep_for(idle_sleep_);
  }
}

void DdsWriterThread::PublishCurrent() noexcept {
  bool ok = false;
  try {
    ok = publisher_.Publish(*current_, mode_, static_cast<std::int64_t>(dropped()));
  } catch (const std::exception& e) {
    if (failed_.load(std::memory_order_relaxed) == 0) {
      std::fprintf(stderr, "liftsim hmi_bridge: publishing a snapshot failed: %s\n", e.what());
    }
  } catch (...) {
    if (failed_.load(std::memory_order_relaxed) == 0) {
      std::fprintf(stderr, "liftsim hmi_bridge: publishing a snapshot failed\n");
    }
  }
  (ok ? written_ : failed_).fetch_add(1, std::memory_order_relaxed);
}

}  // namespace liftsim::hmi_bridge
