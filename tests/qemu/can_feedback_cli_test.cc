// `liftsim run --can-feedback`: the HIL feedback end to end through the command line, without a
// CAN bus. A candump joystick log with drive.sh's sequence is replayed in fast mode and the
// feedback is written to a candump log (stamped in simulation time), so every check of the
// SocketCAN VM test applies exactly (rates to the nanosecond), and two runs give the same bytes.
// The UDP transmitter is checked against a cannelloni receiver on 127.0.0.1.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "feedback_check.h"
#include "feedback_expectations.h"
#include "liftsim/io/bjm.h"
#include "liftsim/io/candump_log.h"
#include "liftsim/io/dbc.h"
#include "liftsim/io/feedback_frames.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/udp_transport.h"
#include "subprocess.h"

namespace liftsim::qemu_test {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kLogEpochNs = 1'700'000'000LL * 1'000'000'000;
const char* const kScenario = LIFTSIM_QEMU_DIR "/vm_crane.yaml";

std::string TempDir() {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("liftsim_can_feedback_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

// drive.sh's sequence as a candump log: BJM1 and BJM2 every 20 ms.
std::vector<io::TimedCanFrame> JoystickSequence() {
  struct PhaseSpec {
    int frames;
    double x1, y1, y2;  // BJM1 X, BJM1 Y, BJM2 Y
  };
  const PhaseSpec phases[] = {
      {50, 0, 0, 0},    // neutral
      {100, 1, 0, 0},   // slew right
      {100, 0, -1, 0},  // boom up (Y back)
      {100, 0, 0, 1},   // lower the hook (BJM2 Y forward)
      {50, 0, 0, 0},    // neutral
      {50, 1, 0, 0},    // slew right, then silence
  };
  std::vector<io::TimedCanFrame> frames;
  std::int64_t t = 0;
  for (const PhaseSpec& p : phases) {
    for (int i = 0; i < p.frames; ++i) {
      frames.push_back({io::EncodeBjmFrame(io::kPgnBjm2, 0x33, io::BjmFieldsFromAxes(0, p.y2)),
                        kLogEpochNs + t});
      frames.push_back({io::EncodeBjmFrame(io::kPgnBjm1, 0x33, io::BjmFieldsFromAxes(p.x1, p.y1)),
                        kLogEpochNs + t});
      t += 20 * kMs;
    }
  }
  return frames;
}

void WriteLog(const std::string& path, const std::vector<io::TimedCanFrame>& frames) {
  std::ofstream f(path);
  for (const io::TimedCanFrame& frame : frames)
    f << io::FormatCandumpLine(frame, "vcan0") << "\n";
}

class CanFeedbackCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TempDir();
    joystick_ = JoystickSequence();
    WriteLog(dir_ + "/joystick.log", joystick_);
    const io::DbcLoadResult dbc = io::LoadDbcFile(LIFTSIM_DBC_FILE);
    ASSERT_TRUE(dbc.ok()) << dbc.error;
    db_ = dbc.database;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  testing::ProcessResult Run(const std::vector<std::string>& extra) {
    std::vector<std::string> argv{LIFTSIM_BINARY, "run",      kScenario,    "--mode",
                                  "fast",         "--no-dds", "--no-status"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return testing::RunProcess(argv, 120.0);
  }

  std::string dir_;
  std::vector<io::TimedCanFrame> joystick_;
  io::DbcDatabase db_;
};

TEST_F(CanFeedbackCliTest, CandumpFeedbackPassesTheVmTestsChecksExactly) {
  const testing::ProcessResult r =
      Run({"--duration", "10.5", "--can", "candump:" + dir_ + "/joystick.log", "--can-feedback",
           "candump:" + dir_ + "/feedback.log", "--csv", dir_ + "/run.csv", "--csv-rate", "50",
           "--summary-json", dir_ + "/summary.json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("liftsim: CAN feedback candump:" + dir_ +
                       "/feedback.log: 1684 frames sent "
                       "(angles 526, hoist 526, load 526, status 106), 0 dropped"),
            std::string::npos)
      << r.out;

  RunUnderTest run;
  run.capture = DecodeCapture(testing::ReadFile(dir_ + "/feedback.log"), db_);
  // The joystick frames in simulation time (the log replays relative to its first frame).
  for (io::TimedCanFrame f : joystick_) {
    f.time_ns -= kLogEpochNs;
    run.capture.joystick.push_back(f);
  }
  run.csv = ParseCsv(testing::ReadFile(dir_ + "/run.csv"));
  run.summary = nlohmann::json::parse(testing::ReadFile(dir_ + "/summary.json"));
  run.dt_s = run.summary["dt_s"].get<double>();
  run.wall_clock = false;
  EXPECT_EQ(run.capture.other_frames, 0u);
  ExpectFramesWellFormed(run);
  ExpectConfiguredRates(run);
  ExpectCountersMatchCapture(run);
  ExpectValuesMatchTheCraneState(run);
  ExpectCommandedDirections(run);
  ExpectWatchdogAlarmAndStop(run);

  // Deterministic: the same run gives the same bytes.
  const testing::ProcessResult again =
      Run({"--duration", "10.5", "--can", "candump:" + dir_ + "/joystick.log", "--can-feedback",
           "candump:" + dir_ + "/again.log"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(testing::ReadFile(dir_ + "/again.log"), testing::ReadFile(dir_ + "/feedback.log"));
}

TEST_F(CanFeedbackCliTest, SettingsInTheSpec) {
  const testing::ProcessResult r =
      Run({"--duration", "1", "--rate", "1000", "--can-feedback",
           "candump:" + dir_ + "/fb.log?sa=0x90&rate=100&status-rate=0", "--summary-json",
           dir_ + "/summary.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CandumpLog log = io::LoadCandumpLog(dir_ + "/fb.log");
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(log.frames.size(), 3u * 101u);  // 0..1 s at 100 Hz, no status
  for (const io::TimedCanFrame& f : log.frames) {
    EXPECT_EQ(io::J1939SourceAddress(f.frame.id), 0x90);
    EXPECT_EQ(f.time_ns % (10 * kMs), 0);
    EXPECT_NE(io::J1939Pgn(f.frame.id), io::kPgnFeedbackStatus);
  }
  // Without a CAN input the joystick statuses are "not available" (checked in the frames of a
  // default run).
  const testing::ProcessResult d =
      Run({"--duration", "0.2", "--can-feedback", "candump:" + dir_ + "/d.log"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const DecodedCapture c = DecodeCapture(testing::ReadFile(dir_ + "/d.log"), db_);
  int statuses = 0;
  for (const FeedbackFrameValues& v : c.feedback) {
    if (v.message != "FbStatus") continue;
    ++statuses;
    EXPECT_EQ(v.raw.at("FbJoystickLost"), 3);
    EXPECT_EQ(v.raw.at("FbNeutralHold"), 3);
  }
  EXPECT_EQ(statuses, 3);  // 0, 100, 200 ms
}

TEST_F(CanFeedbackCliTest, UdpFeedbackReachesALoopbackReceiver) {
  io::CannelloniUdpReceiver receiver{io::UdpReceiverOptions{}};
  std::string error;
  ASSERT_TRUE(receiver.Start(&error)) << error;
  const std::string spec = "udp://127.0.0.1:" + std::to_string(receiver.bound_port());
  const testing::ProcessResult r =
      Run({"--duration", "2", "--can-feedback", spec, "--summary-json", dir_ + "/summary.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadFile(dir_ + "/summary.json"));
  const std::uint64_t sent = summary["can_feedback"][0]["frames_sent"].get<std::uint64_t>();
  EXPECT_EQ(sent, 3u * 101u + 21u);
  std::uint64_t got = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got < sent && std::chrono::steady_clock::now() < deadline) {
    io::TimedCanFrame f;
    while (receiver.ring()->TryPop(&f)) {
      io::FeedbackFrame kind;
      if (io::FeedbackFrameOfId(f.frame.id, &kind)) ++got;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(got, sent);
  EXPECT_EQ(receiver.counters().malformed_datagrams, 0u);
}

TEST_F(CanFeedbackCliTest, BadSpecsGiveOneLineAndExitTwo) {
  for (const std::string& spec :
       {std::string("can:nosuchcan0"), std::string("udp://10.0.0.1:20001"),
        std::string("udp://127.0.0.1:0"), "candump:" + dir_ + "/x.log?sa=300",
        "candump:" + dir_ + "/x.log?rate=2000", std::string("candump:/no/such/dir/x.log"),
        std::string("serial:ttyS0")}) {
    const testing::ProcessResult r = Run({"--duration", "0.1", "--can-feedback", spec});
    EXPECT_EQ(r.exit_code, 2) << spec << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << spec << ": " << r.err;
    EXPECT_NE(r.err.find(spec.substr(0, spec.find('?'))), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace liftsim::qemu_test
