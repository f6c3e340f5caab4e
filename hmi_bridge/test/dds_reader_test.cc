#include "liftsim/hmi_bridge/dds_reader.h"

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/hmi_bridge/dds_publisher.h"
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

std::vector<liftsim_CraneState> OfCrane(const std::vector<liftsim_CraneState>& samples,
                                        const std::string& id) {
  std::vector<liftsim_CraneState> out;
  for (const auto& s : samples) {
    if (id == s.id) out.push_back(s);
  }
  return out;
}

auto OfCraneId(const std::string& id) {
  return [id](const liftsim_CraneState& s) { return id == s.id; };
}

TEST(DdsReaderTest, TakesNothingWhenNothingWasWritten) {
  DdsReader<liftsim_CraneState> reader(TestDomain());
  EXPECT_GT(reader.reader(), 0);
  EXPECT_TRUE(OfCrane(reader.Take(), TestModel().cranes[0].id).empty());
  reader.WaitForData(20ms);  // whatever another test process may write, none of it is ours
  EXPECT_TRUE(OfCrane(reader.Take(), TestModel().cranes[0].id).empty());
}

TEST(DdsReaderTest, WaitForDataTimesOutWithoutData) {
  DdsReader<liftsim_PayloadState> reader(TestDomain());
  // Nothing of this process writes; should another test process write on this domain id, data
  // can arrive, but never without a matched writer.
  if (reader.WaitForData(30ms)) {
    EXPECT_GT(reader.matched_writers(), 0u);
  }
}

TEST(DdsReaderTest, SeesAWriterAndWakesUpForItsData) {
  const Model model = TestModel();
  DdsReader<liftsim_CraneState> reader(TestDomain());
  DdsPublisher publisher(model, Options());
  EXPECT_TRUE(reader.WaitForWriters(1, 5s));
  EXPECT_GE(reader.matched_writers(), 1u);
  std::thread writer([&] {
    std::this_thread::sleep_for(20ms);
    publisher.Publish(TestSnapshot(5), RunMode::kRealtime);
  });
  const auto samples = reader.TakeAtLeast(1, 5s, OfCraneId(model.cranes[0].id));
  writer.join();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].step, 5);
  EXPECT_EQ(samples[0].tension_N, TestSnapshot(5).outputs.cranes[0].tension_N);
}

TEST(DdsReaderTest, TakesEverySampleAcrossBatches) {
  const Model model = TestModel();
  auto participant = std::make_shared<DdsParticipant>(TestDomain());
  DdsReader<liftsim_CraneState> cranes(participant);
  DdsReader<liftsim_VesselState> vessels(participant);  // readers share a participant
  DdsPublisher publisher(model, Options());
  constexpr std::size_t kSnapshots = 150;  // 300 crane samples: several 64-sample batches
  for (std::size_t step = 0; step < kSnapshots; ++step) {
    ASSERT_TRUE(publisher.Publish(TestSnapshot(static_cast<std::int64_t>(step)), RunMode::kFast));
  }
  const auto taken = cranes.TakeAtLeast(2 * kSnapshots, 5s, [&](const liftsim_CraneState& s) {
    return model.cranes[0].id == s.id || model.cranes[1].id == s.id;
  });
  const auto a = OfCrane(taken, model.cranes[0].id);
  const auto b = OfCrane(taken, model.cranes[1].id);
  ASSERT_EQ(a.size(), kSnapshots);
  ASSERT_EQ(b.size(), kSnapshots);
  for (std::size_t i = 0; i < kSnapshots; ++i) {
    EXPECT_EQ(a[i].step, static_cast<std::int64_t>(i));  // oldest first per instance
    EXPECT_EQ(b[i].step, static_cast<std::int64_t>(i));
  }
  EXPECT_TRUE(OfCrane(cranes.Take(), model.cranes[0].id).empty());  // taken means gone
  EXPECT_GE(vessels.Take().size(), kSnapshots);
}

// ---- across processes, over the loopback interface ------------------------------------------

constexpr const char* kChildCraneEnv = "LIFTSIM_HMI_BRIDGE_CHILD_CRANE";

// Not a test of its own: the body of the child process the next test starts (this executable,
// run with --gtest_also_run_disabled_tests and a filter selecting only this). Publishes a crane
// until a reader has matched and 100 snapshots went out, for 20 s at most.
TEST(DdsReaderChildProcess, DISABLED_PublishCraneState) {
  const char* crane_id = std::getenv(kChildCraneEnv);  // NOLINT(concurrency-mt-unsafe)
  if (crane_id == nullptr)
    GTEST_SKIP() << "only run as the child of ReadsCraneStateFromAnotherProcessOverLoopback";
  Model model = TestModel();
  model.cranes.resize(1);
  model.cranes[0].id = crane_id;
  DdsPublisher publisher(model, Options());
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  int after_match = 0;
  for (std::int64_t step = 0; after_match < 100 && std::chrono::steady_clock::now() < deadline;
       ++step) {
    dds_publication_matched_status_t matched{};
    ASSERT_EQ(dds_get_publication_matched_status(publisher.writer(2), &matched), DDS_RETCODE_OK);
    Snapshot snap = TestSnapshot(step);
    snap.outputs.num_cranes = 1;
    ASSERT_TRUE(publisher.Publish(snap, RunMode::kRealtime));
    if (matched.current_count > 0) ++after_match;
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(after_match, 100);
}

TEST(DdsReaderTest, ReadsCraneStateFromAnotherProcessOverLoopback) {
  const std::string crane_id = test_support::UniqueId("remote_crane");
  DdsReader<liftsim_CraneState> reader(TestDomain());

  std::vector<std::string> env_strings{
      std::string(kChildCraneEnv) + "=" + crane_id,
      "LIFTSIM_TEST_DDS_DOMAIN=" + std::to_string(TestDomain().domain_id)};
  std::vector<char*> env;
  env.reserve(env_strings.size() + 64);
  for (std::string& s : env_strings)
    env.push_back(s.data());
  for (char** e = environ; *e != nullptr; ++e)
    env.push_back(*e);
  env.push_back(nullptr);
  std::string exe = "/proc/self/exe";
  std::string all = "--gtest_also_run_disabled_tests";
  std::string filter = "--gtest_filter=DdsReaderChildProcess.DISABLED_PublishCraneState";
  char* argv[] = {exe.data(), all.data(), filter.data(), nullptr};
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, argv, env.data()), 0);

  EXPECT_TRUE(reader.WaitForWriters(1, 20s)) << "no writer discovered over loopback";
  const auto samples = reader.TakeAtLeast(20, 20s, OfCraneId(crane_id));
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;

  ASSERT_GE(samples.size(), 20u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_GT(samples[i].step, samples[i - 1].step);  // in order, no duplicates
  }
  const liftsim_CraneState& s = samples.back();
  const Snapshot snap = TestSnapshot(s.step);
  const CraneOutputs& expected = snap.outputs.cranes[0];
  EXPECT_EQ(s.tension_N, expected.tension_N);
  EXPECT_EQ(s.boom_tip_m.x, expected.p_WT.x());
  EXPECT_EQ(s.slack, expected.slack);
}

}  // namespace
}  // namespace liftsim::hmi_bridge
