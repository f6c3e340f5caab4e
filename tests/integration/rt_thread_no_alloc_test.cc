// After start, the real-time loop thread never allocates: the whole loop as `liftsim run` wires
// it (the CAN command input replaying a candump log, the step, the DDS writer sink and a CSV
// sink) runs under a global operator new that counts the allocations of the loop thread.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "csv_sink.h"
#include "liftsim/hmi_bridge/dds_publisher.h"
#include "liftsim/hmi_bridge/dds_writer_thread.h"
#include "liftsim/io/bjm.h"
#include "liftsim/io/can_command_input.h"
#include "liftsim/io/frame_source.h"
#include "liftsim/io/j1939.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/step.h"
#include "liftsim/scenarios/loader.h"
#include "snapshot_sink.h"
#include "subprocess.h"

namespace {

thread_local bool t_counting = false;
std::atomic<long> g_loop_allocations{0};

void* CountedAlloc(std::size_t n) {
  if (t_counting) g_loop_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) { return CountedAlloc(n); }
void* operator new[](std::size_t n) { return CountedAlloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace liftsim {
namespace {

// Marks the loop thread at its first poll, so every later allocation on it is counted.
class MarkLoopThread : public InputProvider {
 public:
  void Poll(std::int64_t, double, Inputs*) noexcept override { t_counting = true; }
};

TEST(RtThreadNoAlloc, LoopThreadDoesNotAllocateAfterStart) {
  const auto loaded =
      scenarios::LoadScenarioFile(LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml");
  ASSERT_TRUE(loaded.ok()) << scenarios::FormatErrors(loaded.errors);
  const Model& model = loaded.scenario->model;

  std::vector<io::TimedCanFrame> frames;
  for (int i = 0; i < 200; ++i) {
    frames.push_back({io::EncodeBjmFrame(io::kPgnBjm1, 0x33,
                                         io::BjmFieldsFromAxes(0.5, i % 2 ? 0.2 : -0.2)),
                      std::int64_t{i} * 20'000'000});
  }
  io::LogFrameSource source(frames);
  io::ConsumedCanRing consumed;
  io::CanCommandInputConfig config;
  config.step_period_ns = 1'000'000;
  io::CanCommandInput can(&source, config, &consumed);

  hmi_bridge::DdsPublisherOptions po;
  po.domain.domain_id = static_cast<std::uint32_t>(testing::TestDomainId());
  hmi_bridge::DdsPublisher publisher(model, po);
  hmi_bridge::DdsWriterThread dds(publisher, RunMode::kFast);
  app::CsvWriter csv(model, ::testing::TempDir() + "/liftsim_no_alloc.csv");
  app::SnapshotSink csv_sink([&csv](const Snapshot& s) { csv.Write(s.outputs); });

  MarkLoopThread mark;
  Executive exec(model, MakeInitialState(model), {RunMode::kFast, 6000});
  exec.AddInputProvider(&mark);
  exec.AddInputProvider(&can);
  exec.AddSink(&dds, 20, true);
  exec.AddSink(&csv_sink, 10, true);
  dds.Start();
  csv_sink.Start();
  exec.Start();
  io::ConsumedCanFrame f;
  while (!exec.finished()) {
    while (consumed.TryPop(&f)) {
    }
  }
  exec.Join();
  dds.Stop();
  csv_sink.Stop();
  EXPECT_EQ(exec.Report().steps, 6000);
  EXPECT_GT(can.counters().frames_decoded, 100u);  // the input really ran
  EXPECT_GT(dds.written(), 250u);
  EXPECT_EQ(g_loop_allocations.load(), 0) << "heap allocations on the real-time loop thread";
}

// The counter works: an allocation on a marked thread is seen.
TEST(RtThreadNoAlloc, CounterSeesAllocationsOnAMarkedThread) {
  const long before = g_loop_allocations.load();
  std::thread([] {
    t_counting = true;
    auto* p = new int(3);
    delete p;
  }).join();
  EXPECT_EQ(g_loop_allocations.load(), before + 1);
}

}  // namespace
}  // namespace liftsim
