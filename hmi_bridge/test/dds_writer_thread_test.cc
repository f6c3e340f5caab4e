#include "liftsim/hmi_bridge/dds_writer_thread.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/hmi_bridge/dds_reader.h"
#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

using namespace std::chrono_literals;
using test_support::TestDomain;
using test_support::TestModel;
using test_support::TestSnapshot;
using test_support::UniqueSimId;

DdsPublisherOptions Options() {
  DdsPublisherOptions options;
  options.domain = TestDomain();
  options.sim_id = UniqueSimId();
  return options;
}

bool OfModel(const Model& model, const liftsim_CraneState& s) {
  return model.cranes[0].id == s.id || model.cranes[1].id == s.id;
}

// The steps of the CraneState samples of crane `id`, in arrival order.
std::vector<std::int64_t> StepsOf(const std::vector<liftsim_CraneState>& samples,
                                  const std::string& id) {
  std::vector<std::int64_t> steps;
  for (const auto& s : samples) {
    if (id == s.id) steps.push_back(s.step);
  }
  return steps;
}

std::vector<std::int64_t> Range(std::int64_t n) {
  std::vector<std::int64_t> r;
  for (std::int64_t i = 0; i < n; ++i)
    r.push_back(i);
  return r;
}

TEST(DdsWriterThreadTest, IsAnOutputSink) {
  const Model model = TestModel();
  DdsPublisher publisher(model, Options());
  auto thread = std::make_unique<DdsWriterThread>(publisher, RunMode::kRealtime);
  OutputSink* sink = thread.get();
  EXPECT_TRUE(sink->Publish(TestSnapshot(0)));
  EXPECT_EQ(thread->pending(), 1u);
}

TEST(DdsWriterThreadTest, DeliversEverySnapshotWhenTheConsumerKeepsUp) {
  const Model model = TestModel();
  constexpr std::int64_t kSnapshots = 600;  // more than the ring holds
  DdsReader<liftsim_CraneState> reader(TestDomain(), DdsReaderOptions{2 * kSnapshots});
  DdsPublisher publisher(model, Options());
  auto thread = std::make_unique<DdsWriterThread>(publisher, RunMode::kRealtime, 50us);
  thread->Start();
  for (std::int64_t step = 0; step < kSnapshots; ++step) {
    // Keep the producer below the consumer's pace: wait while the ring is more than half full.
    while (thread->pending() > DdsWriterThread::kRingCapacity / 2)
      std::this_thread::sleep_for(1ms);
    ASSERT_TRUE(thread->Publish(TestSnapshot(step))) << step;
  }
  thread->Stop();
  EXPECT_EQ(thread->written(), static_cast<std::uint64_t>(kSnapshots));
  EXPECT_EQ(thread->dropped(), 0u);
  EXPECT_EQ(thread->failed(), 0u);
  EXPECT_EQ(thread->pending(), 0u);

  const auto samples = reader.TakeAtLeast(
      2 * kSnapshots, 10s, [&](const liftsim_CraneState& s) { return OfModel(model, s); });
  EXPECT_EQ(StepsOf(samples, model.cranes[0].id), Range(kSnapshots));
  EXPECT_EQ(StepsOf(samples, model.cranes[1].id), Range(kSnapshots));
}

TEST(DdsWriterThreadTest, CountsDropsWhenTheRingIsFullAndStopDrainsIt) {
  const Model model = TestModel();
  constexpr std::int64_t kExtra = 10;
  constexpr auto kCapacity = static_cast<std::int64_t>(DdsWriterThread::kRingCapacity);
  auto participant = std::make_shared<DdsParticipant>(TestDomain());
  DdsReader<liftsim_CraneState> reader(participant, DdsReaderOptions{1000});
  DdsReader<liftsim_SimStatus> status_reader(participant, DdsReaderOptions{1000});
  DdsPublisher publisher(model, Options());
  auto thread = std::make_unique<DdsWriterThread>(publisher, RunMode::kRealtime);

  // Not started: nothing consumes, the ring fills, then refuses.
  for (std::int64_t step = 0; step < kCapacity; ++step) {
    ASSERT_TRUE(thread->Publish(TestSnapshot(step))) << step;
  }
  for (std::int64_t step = kCapacity; step < kCapacity + kExtra; ++step) {
    EXPECT_FALSE(thread->Publish(TestSnapshot(step))) << step;
  }
  EXPECT_EQ(thread->dropped(), static_cast<std::uint64_t>(kExtra));
  EXPECT_EQ(thread->written(), 0u);

  thread->Start();
  thread->Stop();  // publishes what the ring holds before joining
  EXPECT_EQ(thread->written(), static_cast<std::uint64_t>(kCapacity));
  EXPECT_EQ(thread->pending(), 0u);

  const auto samples = reader.TakeAtLeast(
      2 * kCapacity, 10s, [&](const liftsim_CraneState& s) { return OfModel(model, s); });
  EXPECT_EQ(StepsOf(samples, model.cranes[0].id), Range(kCapacity));  // the first 256, in order
  std::int64_t last_dropped = -1;
  const auto ours = [](const liftsim_SimStatus& s) { return s.sim_id == UniqueSimId(); };
  for (const auto& s : status_reader.TakeAtLeast(kCapacity, 10s, ours)) {
    last_dropped = s.dropped_snapshots;
  }
  EXPECT_EQ(last_dropped, kExtra);  // SimStatus reports the drops
}

TEST(DdsWriterThreadTest, StopIsIdempotentAndStartTwiceThrows) {
  const Model model = TestModel();
  DdsPublisher publisher(model, Options());
  auto thread = std::make_unique<DdsWriterThread>(publisher, RunMode::kFast);
  thread->Stop();  // before Start: nothing to do
  thread->Start();
  EXPECT_THROW(thread->Start(), std::logic_error);
  thread->Stop();
  thread->Stop();
}

TEST(DdsWriterThreadTest, AnExceptionFromTheTapCountsAsAFailureAndTheThreadGoesOn) {
  const Model model = TestModel();
  DdsPublisherOptions options = Options();
  int calls = 0;
  options.cdr_tap = [&calls](std::string_view, std::string_view, std::uint64_t, const std::uint8_t*,
                             std::size_t) {
    if (++calls == 1) throw std::runtime_error("tap failure (expected by the test)");
  };
  DdsPublisher publisher(model, options);
  auto thread = std::make_unique<DdsWriterThread>(publisher, RunMode::kRealtime);
  ASSERT_TRUE(thread->Publish(TestSnapshot(0)));
  ASSERT_TRUE(thread->Publish(TestSnapshot(1)));
  thread->Start();
  thread->Stop();
  EXPECT_EQ(thread->failed(), 1u);
  EXPECT_EQ(thread->written(), 1u);
}

}  // namespace
}  // namespace liftsim::hmi_bridge
