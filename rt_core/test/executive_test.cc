#include "liftsim/rt_core/executive.h"

#include <gtest/gtest.h>

#include <vector>

#include "liftsim/rt_core/spsc_ring.h"
#include "liftsim/rt_core/step.h"
#include "test_models.h"

namespace liftsim {
namespace {

class RecordingProvider : public InputProvider {
 public:
  void Poll(std::int64_t step, double time_s, Inputs* inputs) noexcept override {
    if (step != expected_step_) ++mismatches_;
    ++expected_step_;
    last_time_s_ = time_s;
    inputs->cranes[0].slew = 1.0;
  }
  std::int64_t expected_step_ = 0;
  int mismatches_ = 0;
  double last_time_s_ = -1.0;
};

class RingSink : public OutputSink {
 public:
  bool Publish(const Snapshot& s) noexcept override { return ring.TryPush(s.outputs.step); }
  SpscRing<std::int64_t, 16> ring;
};

Model Finalized() {
  Model m = testing::FixedCraneModel();
  EXPECT_EQ(FinalizeModel(&m), "");
  return m;
}

TEST(Executive, FastModeRunsExactlyMaxStepsAndFeedsLosslessSinks) {
  const Model model = Finalized();
  Executive exec(model, MakeInitialState(model), {RunMode::kFast, 5000});
  RecordingProvider provider;
  RingSink every_tenth;  // small ring: the loop must wait for the consumer
  exec.AddInputProvider(&provider);
  exec.AddSink(&every_tenth, 10, /*lossless=*/true);
  exec.Start();
  std::vector<std::int64_t> steps;
  std::int64_t s = 0;
  while (!exec.finished() || !every_tenth.ring.empty()) {
    if (every_tenth.ring.TryPop(&s)) steps.push_back(s);
  }
  exec.Join();
  const ExecutiveReport r = exec.Report();
  EXPECT_EQ(r.steps, 5000);
  EXPECT_EQ(exec.final_state().step, 5000);
  EXPECT_EQ(provider.mismatches_, 0);
  EXPECT_DOUBLE_EQ(provider.last_time_s_, 4999 * model.dt_s);
  ASSERT_EQ(steps.size(), 501u);  // step 0 (initial) and every tenth step to 5000
  for (std::size_t i = 0; i < steps.size(); ++i)
    EXPECT_EQ(steps[i], static_cast<int>(i) * 10);
  EXPECT_EQ(r.dropped_snapshots, 0);
  EXPECT_GT(exec.final_state().cranes[0].slew.position, model.initial.cranes[0].slew_rad);
  EXPECT_EQ(r.step_cost.count, 5000);
  EXPECT_LE(r.step_cost.min_ns, r.step_cost.median_ns);
  EXPECT_LE(r.step_cost.median_ns, r.step_cost.p99_ns);
  EXPECT_LE(r.step_cost.p99_ns, r.step_cost.max_ns);
}

// Realtime mode is paced by absolute deadlines: N steps never finish before N periods.
TEST(Executive, RealtimeModeIsPacedAndDropsForSlowSinks) {
  const Model model = Finalized();
  Executive exec(model, MakeInitialState(model), {RunMode::kRealtime, 300});
  RingSink never_drained;
  exec.AddSink(&never_drained, 1, /*lossless=*/true);  // lossless means nothing in realtime
  exec.Start();
  exec.Join();
  const ExecutiveReport r = exec.Report();
  EXPECT_EQ(r.steps, 300);
  EXPECT_GE(r.wall_time_s, 300 * model.dt_s * 0.999);
  EXPECT_EQ(r.dropped_snapshots, 301 - 16);
  EXPECT_EQ(r.wakeup_latency.count, 300);
  // Whatever the system permitted, the report says what the loop thread got.
  EXPECT_NE(r.scheduling.find("SCHED_"), std::string::npos) << r.scheduling;
}

TEST(Executive, RequestStopEndsAnUnboundedRun) {
  const Model model = Finalized();
  Executive exec(model, MakeInitialState(model), {RunMode::kFast, -1});
  exec.Start();
  while (exec.current_step() < 100) {
  }
  exec.RequestStop();
  exec.Join();
  EXPECT_TRUE(exec.finished());
  EXPECT_GE(exec.Report().steps, 100);
}

}  // namespace
}  // namespace liftsim
