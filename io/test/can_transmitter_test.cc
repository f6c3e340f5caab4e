#include "liftsim/io/can_transmitter.h"

#include <gtest/gtest.h>
#include <net/if.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/io/candump_log.h"
#include "liftsim/io/socketcan.h"

namespace liftsim::io {
namespace {

std::vector<TimedCanFrame> SomeFrames() {
  std::vector<TimedCanFrame> frames;
  for (int i = 0; i < 5; ++i) {
    const auto b = static_cast<std::uint8_t>(i);
    frames.push_back(TimedCanFrame{
        MakeExtendedFrame(0x0CFF5080U + (static_cast<std::uint32_t>(i) << 8),
                          {b, 1, 2, 3, 4, 5, 6, b}),
        20'000'000LL * i + 1'999});  // sub-microsecond parts are truncated in candump logs
  }
  return frames;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("liftsim_tx_" + std::to_string(getpid()) + "_" + name))
      .string();
}

TEST(CandumpFileTransmitterTest, WritesALogThatReadsBack) {
  const std::string path = TempPath("a.log");
  const std::vector<TimedCanFrame> frames = SomeFrames();
  {
    CandumpFileTransmitter tx(path);
    std::string error;
    ASSERT_TRUE(tx.Open(&error)) << error;
    EXPECT_EQ(tx.Describe(), "candump:" + path);
    ASSERT_TRUE(tx.Send(std::span(frames).first(2), &error)) << error;
    ASSERT_TRUE(tx.Send(std::span(frames).subspan(2), &error)) << error;
    ASSERT_TRUE(tx.Close(&error)) << error;
    ASSERT_TRUE(tx.Close(&error)) << error;  // idempotent
    EXPECT_EQ(tx.counters().frames_sent, 5u);
    EXPECT_EQ(tx.counters().errors, 0u);
  }
  const CandumpLog log = LoadCandumpLog(path);
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(log.frames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(log.frames[i].frame, frames[i].frame);
    EXPECT_EQ(log.frames[i].time_ns, frames[i].time_ns / 1000 * 1000);
  }
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[128] = {};
  ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);
  std::fclose(f);
  EXPECT_STREQ(line, "(0000000000.000001) liftsim 0CFF5080#0001020304050600\n");
  std::filesystem::remove(path);
}

TEST(CandumpFileTransmitterTest, ReportsFilesItCannotCreate) {
  std::string error;
  const CanSpecResult spec = ParseCanSpec("candump:/nonexistent/dir/fb.log");
  ASSERT_TRUE(spec.ok());
  EXPECT_EQ(OpenCanTransmitter(spec.spec, {}, &error), nullptr);
  EXPECT_EQ(error,
            "CAN spec 'candump:/nonexistent/dir/fb.log': /nonexistent/dir/fb.log: cannot create "
            "the candump log (No such file or directory)");
}

TEST(CannelloniUdpTransmitterTest, SendsToALoopbackReceiver) {
  CannelloniUdpReceiver receiver{UdpReceiverOptions{}};
  std::string error;
  ASSERT_TRUE(receiver.Start(&error)) << error;
  const CanSpecResult spec =
      ParseCanSpec("udp://127.0.0.1:" + std::to_string(receiver.bound_port()));
  ASSERT_TRUE(spec.ok()) << spec.error;
  std::unique_ptr<CanTransmitter> tx = OpenCanTransmitter(spec.spec, {}, &error);
  ASSERT_NE(tx, nullptr) << error;
  const std::vector<TimedCanFrame> frames = SomeFrames();
  ASSERT_TRUE(tx->Send(frames, &error)) << error;
  EXPECT_EQ(tx->counters().frames_sent, frames.size());
  std::vector<CanFrame> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got.size() < frames.size() && std::chrono::steady_clock::now() < deadline) {
    TimedCanFrame f;
    while (receiver.ring()->TryPop(&f))
      got.push_back(f.frame);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(got.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(got[i], frames[i].frame);
  EXPECT_TRUE(tx->Close(&error));
}

TEST(CannelloniUdpTransmitterTest, RefusesPortZeroAndNonLoopbackHosts) {
  std::string error;
  CanSpec spec;
  spec.kind = CanSpecKind::kUdp;
  spec.host = "127.0.0.1";
  spec.port = 0;
  EXPECT_EQ(OpenCanTransmitter(spec, {}, &error), nullptr);
  EXPECT_EQ(error,
            "CAN spec 'udp://127.0.0.1:0': port 0: a UDP destination needs a port in 1..65535");
  // The network rule: refused before any socket is made.
  spec.host = "10.0.0.1";
  spec.port = 20001;
  EXPECT_EQ(OpenCanTransmitter(spec, {}, &error), nullptr);
  EXPECT_NE(error.find("not a loopback address"), std::string::npos) << error;
}

TEST(SocketCanTransmitterTest, NamesAMissingInterface) {
  std::string error;
  const CanSpecResult spec = ParseCanSpec("can:nosuchcan7");
  ASSERT_TRUE(spec.ok());
  EXPECT_EQ(OpenCanTransmitter(spec.spec, {}, &error), nullptr);
  EXPECT_EQ(error, "CAN spec 'can:nosuchcan7': no such CAN interface nosuchcan7");
}

TEST(SocketCanTransmitterTest, RefusesANonCanInterfaceOrAKernelWithoutCan) {
  SocketCanTransmitter tx("lo");
  std::string error;
  EXPECT_FALSE(tx.Open(&error));
  // On a kernel without CAN (as in CI) the socket cannot be made; with CAN, lo is not a CAN
  // interface.
  const bool no_can = error.starts_with("SocketCAN is not supported by this kernel");
  EXPECT_TRUE(no_can || error == "lo is not a CAN interface") << error;
  EXPECT_FALSE(tx.Send(SomeFrames(), &error));
  EXPECT_EQ(tx.counters().frames_dropped, 5u);
}

// With a vcan interface on the host (not in CI: its kernel has no CAN; the VM test in
// tests/qemu covers SocketCAN there), frames go out and a receiver on the same bus sees them.
TEST(SocketCanTransmitterTest, SendsOnVcanWhenTheHostHasIt) {
  const char* env = std::getenv("LIFTSIM_TEST_VCAN");
  const std::string iface = env != nullptr ? env : "vcan0";
  if (if_nametoindex(iface.c_str()) == 0) {
    GTEST_SKIP() << "no " << iface << " on this host (set LIFTSIM_TEST_VCAN to use another)";
  }
  SocketCanReceiver rx(SocketCanOptions{iface, {0xFF50}, 20});
  std::string error;
  if (!rx.Start(&error)) GTEST_SKIP() << error;
  SocketCanTransmitter tx(iface);
  ASSERT_TRUE(tx.Open(&error)) << error;
  const std::vector<TimedCanFrame> frames = SomeFrames();
  ASSERT_TRUE(tx.Send(frames, &error)) << error;
  std::vector<CanFrame> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    TimedCanFrame f;
    while (rx.ring()->TryPop(&f))
      got.push_back(f.frame);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // The receiver's filter passes PGN 0xFF50 only: the first frame (0x0CFF5080; the others are
  // 0xFF51..0xFF54).
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], frames[0].frame);
}

}  // namespace
}  // namespace liftsim::io
