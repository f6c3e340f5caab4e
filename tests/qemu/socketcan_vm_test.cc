// A real SocketCAN test (issue 5, item 7). The CI kernel has no CAN support, so run_vm.sh boots
// Debian's stock kernel under qemu-system-x86_64 (software emulation) with an initramfs holding
// busybox, the CAN modules, ip, can-utils, liftsim and drive.sh. Inside, liftsim runs on vcan0
// with HIL feedback on vcan0, can-utils send BJM1/BJM2 frames and candump captures the bus; the
// serial console carries the capture, liftsim's CSV and summary back. This program boots the VM
// once and evaluates that output, decoding the frames through io/dbc/liftsim.dbc.
//
// With LIFTSIM_CAN_TEST_IFACE=vcan0 (a host whose kernel has vcan, the interface up), the same
// session runs directly on the host instead (run_host.sh).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "feedback_check.h"
#include "feedback_expectations.h"
#include "liftsim/io/dbc.h"
#include "subprocess.h"

#ifndef LIFTSIM_BINARY
#error "LIFTSIM_BINARY must name the liftsim executable"
#endif

namespace liftsim::qemu_test {
namespace {

class SocketCanVmTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    state_ = new State();
    State& s = *state_;
    const io::DbcLoadResult dbc = io::LoadDbcFile(LIFTSIM_DBC_FILE);
    if (!dbc.ok()) {
      s.setup_error = dbc.error;
      return;
    }
    const char* iface = std::getenv("LIFTSIM_CAN_TEST_IFACE");
    const std::string work = LIFTSIM_QEMU_WORK_DIR;
    const std::string log = work + "/serial.log";
    std::vector<std::string> argv;
    if (iface != nullptr && *iface != '\0') {
      s.where = std::string("host interface ") + iface;
      argv = {LIFTSIM_QEMU_DIR "/run_host.sh",   iface, work, LIFTSIM_BINARY,
              LIFTSIM_QEMU_DIR "/vm_crane.yaml", log};
    } else {
      s.where = "qemu VM";
      argv = {LIFTSIM_QEMU_DIR "/run_vm.sh",     work, LIFTSIM_BINARY,
              LIFTSIM_QEMU_DIR "/vm_crane.yaml", log,  "480"};
    }
    const auto t0 = std::chrono::steady_clock::now();
    const testing::ProcessResult r = testing::RunProcess(argv, 600.0);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %.1f s, exit %d\n%s", s.where.c_str(), s.seconds, r.exit_code, r.err.c_str());
    if (r.exit_code != 0) {
      s.setup_error = s.where + " run failed (exit " + std::to_string(r.exit_code) +
                      (r.timed_out ? ", timed out" : "") + "):\n" + r.out + r.err;
    }
    s.serial = testing::ReadFile(log);
    bool found = false;
    const std::string capture = Section(s.serial, "CAPTURE", &found);
    s.found_capture = found;
    s.run.capture = DecodeCapture(capture, dbc.database);
    s.run.csv = ParseCsv(Section(s.serial, "CSV", &found));
    const std::string summary = Section(s.serial, "SUMMARY", &found);
    s.run.summary = nlohmann::json::parse(summary, nullptr, /*allow_exceptions=*/false);
    if (s.run.summary.is_object() && s.run.summary.contains("dt_s")) {
      s.run.dt_s = s.run.summary["dt_s"].get<double>();
    }
    s.run.wall_clock = true;
    std::printf("%s", Section(s.serial, "LIFTSIM", &found).c_str());
    const std::size_t v = s.serial.find("GUEST-VERDICT:");
    if (v != std::string::npos) {
      s.guest_verdict = s.serial.substr(v, s.serial.find('\n', v) - v);
      if (!s.guest_verdict.empty() && s.guest_verdict.back() == '\r') s.guest_verdict.pop_back();
      std::printf("%s\n", s.guest_verdict.c_str());
    }
  }
  static void TearDownTestSuite() {
    delete state_;
    state_ = nullptr;
  }

  void SetUp() override {
    ASSERT_NE(state_, nullptr);
    ASSERT_EQ(state_->setup_error, "");
  }

  struct State {
    std::string where;
    double seconds = 0.0;
    std::string setup_error;
    std::string serial;
    bool found_capture = false;
    std::string guest_verdict;
    RunUnderTest run;
  };
  static State* state_;
  const RunUnderTest& run() const { return state_->run; }
};

SocketCanVmTest::State* SocketCanVmTest::state_ = nullptr;

TEST_F(SocketCanVmTest, BootsLoadsTheCanModulesAndRunsLiftsim) {
  const State& s = *state_;
  if (s.where == "qemu VM") {
    EXPECT_NE(s.serial.find("LIFTSIM-VM: kernel"), std::string::npos) << s.serial;
    EXPECT_EQ(s.serial.find("insmod"), std::string::npos) << "a module did not load";
    EXPECT_NE(s.serial.find("vcan0: <NOARP,UP,LOWER_UP>"), std::string::npos);
    EXPECT_NE(s.serial.find("LIFTSIM-VM-DONE"), std::string::npos);
  }
  EXPECT_TRUE(s.found_capture) << "no BEGIN-CAPTURE/END-CAPTURE in the output";
  EXPECT_EQ(s.guest_verdict.rfind("GUEST-VERDICT: PASS", 0), 0u) << s.guest_verdict;
  ASSERT_TRUE(run().summary.is_object()) << "no summary";
  // The joystick frames reached liftsim through its SocketCAN receiver.
  const nlohmann::json& can = run().summary["can"][0];
  EXPECT_EQ(can["spec"], "can:vcan0");
  EXPECT_EQ(can["frames_decoded"].get<std::size_t>(), run().capture.joystick.size());
  EXPECT_EQ(can["frames_ignored"].get<int>(), 0);  // the kernel filter passes BJM1/BJM2 only
  // Two trips (BJM1 and BJM2), both when the joystick goes silent at the end.
  EXPECT_EQ(can["watchdog_trips"].get<int>(), 2);
}

TEST_F(SocketCanVmTest, FeedbackFramesAreWellFormed) {
  ExpectFramesWellFormed(run());
}

TEST_F(SocketCanVmTest, FeedbackFramesComeAtTheirConfiguredRates) {
  ExpectConfiguredRates(run());
}

TEST_F(SocketCanVmTest, EveryFrameLiftsimSentIsOnTheBus) {
  ExpectCountersMatchCapture(run());
}

TEST_F(SocketCanVmTest, FeedbackDecodesToTheCranesState) {
  ExpectValuesMatchTheCraneState(run());
}

TEST_F(SocketCanVmTest, JoystickFramesMoveTheCraneInTheCommandedDirections) {
  ExpectCommandedDirections(run());
}

TEST_F(SocketCanVmTest, ALostJoystickRaisesTheAlarmAndStopsTheCrane) {
  ExpectWatchdogAlarmAndStop(run());
}

}  // namespace
}  // namespace liftsim::qemu_test
