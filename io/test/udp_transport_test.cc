#include "liftsim/io/udp_transport.h"

#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <functional>
#include <thread>
#include <vector>

namespace liftsim::io {
namespace {

// Waits (generously) for a condition that depends on datagrams crossing the loopback interface.
bool WaitFor(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

std::int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

CanFrame Numbered(std::uint32_t i) {
  return MakeExtendedFrame(
      0x0CFDD600 | (i & 0xFF),
      {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8), 0, 0, 0, 0, 0, 0});
}

class UdpTransportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(receiver_.Start(&error)) << error;
    ASSERT_NE(receiver_.bound_port(), 0);
    UdpSenderOptions options;
    options.port = receiver_.bound_port();
    sender_ = std::make_unique<CannelloniUdpSender>(options);
    ASSERT_TRUE(sender_->Open(&error)) << error;
  }

  std::vector<TimedCanFrame> Drain(std::size_t expected) {
    std::vector<TimedCanFrame> out;
    WaitFor([&] {
      TimedCanFrame f;
      while (receiver_.ring()->TryPop(&f))
        out.push_back(f);
      return out.size() >= expected;
    });
    return out;
  }

  CannelloniUdpReceiver receiver_{UdpReceiverOptions{}};
  std::unique_ptr<CannelloniUdpSender> sender_;
};

TEST_F(UdpTransportTest, FramesCrossTheLoopbackInterface) {
  const std::int64_t before = MonotonicNowNs();
  std::vector<CanFrame> frames;
  for (std::uint32_t i = 0; i < 10; ++i)
    frames.push_back(Numbered(i));
  std::string error;
  ASSERT_TRUE(sender_->Send(frames, &error)) << error;
  const std::vector<TimedCanFrame> got = Drain(10);
  ASSERT_EQ(got.size(), 10u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].frame, frames[i]) << i;
    EXPECT_GE(got[i].time_ns, before);  // CLOCK_MONOTONIC reception stamp
    EXPECT_LE(got[i].time_ns, MonotonicNowNs());
  }
  const UdpReceiverCounters c = receiver_.counters();
  EXPECT_EQ(c.datagrams, 1u);
  EXPECT_EQ(c.frames, 10u);
  EXPECT_EQ(c.malformed_datagrams, 0u);
  EXPECT_EQ(c.ring_overflows, 0u);
}

TEST_F(UdpTransportTest, LargeBatchesAreSplitIntoDatagrams) {
  std::vector<CanFrame> frames;
  for (std::uint32_t i = 0; i < 300; ++i)
    frames.push_back(Numbered(i));
  std::string error;
  ASSERT_TRUE(sender_->Send(frames, &error)) << error;
  // 13 bytes a frame, 5 of header, at most 1472 bytes: 112 frames per datagram.
  EXPECT_EQ(sender_->datagrams_sent(), 3u);
  const std::vector<TimedCanFrame> got = Drain(300);
  ASSERT_EQ(got.size(), 300u);
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_EQ(got[i].frame, frames[i]) << i;
  EXPECT_EQ(receiver_.counters().datagrams, 3u);
}

TEST_F(UdpTransportTest, MalformedDatagramsAreCountedNotFatal) {
  std::string error;
  ASSERT_TRUE(sender_->SendRaw(std::vector<std::uint8_t>{1, 0, 0, 0, 0}, &error)) << error;
  ASSERT_TRUE(sender_->SendRaw(std::vector<std::uint8_t>{2}, &error)) << error;
  // One good frame, then a second frame cut short: the good one is still delivered.
  std::vector<std::uint8_t> truncated =
      EncodeCannelloni(0, std::vector<CanFrame>{Numbered(1), Numbered(2)});
  truncated.resize(truncated.size() - 3);
  ASSERT_TRUE(sender_->SendRaw(truncated, &error)) << error;
  // A CAN FD frame: rejected, the datagram itself is well-formed.
  ASSERT_TRUE(
      sender_->SendRaw(std::vector<std::uint8_t>{2, 0, 0, 0, 1, 0x80, 0, 0, 1, 0x81, 0, 7}, &error))
      << error;
  ASSERT_TRUE(WaitFor([&] { return receiver_.counters().datagrams == 4; }));
  const UdpReceiverCounters c = receiver_.counters();
  EXPECT_EQ(c.malformed_datagrams, 3u);
  EXPECT_EQ(c.rejected_frames, 1u);
  EXPECT_EQ(c.frames, 1u);
  EXPECT_NE(receiver_.last_problem().find("CAN FD"), std::string::npos) << receiver_.last_problem();
  TimedCanFrame f;
  ASSERT_TRUE(receiver_.ring()->TryPop(&f));
  EXPECT_EQ(f.frame, Numbered(1));
  EXPECT_FALSE(receiver_.ring()->TryPop(&f));

  // The receiver still works afterwards.
  ASSERT_TRUE(sender_->Send(std::vector<CanFrame>{Numbered(3)}, &error)) << error;
  const std::vector<TimedCanFrame> got = Drain(1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].frame, Numbered(3));
}

TEST_F(UdpTransportTest, FullRingCountsOverflows) {
  std::vector<CanFrame> frames;
  for (std::uint32_t i = 0; i < 5000; ++i)
    frames.push_back(Numbered(i));
  std::string error;
  // Send in small batches so the socket buffer never drops datagrams.
  for (std::size_t i = 0; i < frames.size(); i += 500) {
    ASSERT_TRUE(sender_->Send(std::span<const CanFrame>(frames).subspan(i, 500), &error)) << error;
    ASSERT_TRUE(WaitFor([&] { return receiver_.counters().frames == i + 500; }));
  }
  const UdpReceiverCounters c = receiver_.counters();
  EXPECT_EQ(c.frames, 5000u);
  EXPECT_EQ(c.ring_overflows, 5000u - CanRxRing::kCapacity);
  // The ring kept the oldest frames, in order.
  TimedCanFrame f;
  for (std::uint32_t i = 0; i < CanRxRing::kCapacity; ++i) {
    ASSERT_TRUE(receiver_.ring()->TryPop(&f));
    ASSERT_EQ(f.frame, Numbered(i));
  }
  EXPECT_FALSE(receiver_.ring()->TryPop(&f));
}

TEST(UdpTransportRuleTest, ReceiverRefusesNonLoopbackHosts) {
  UdpReceiverOptions options;
  options.host = "192.168.1.10";
  CannelloniUdpReceiver receiver(options);
  std::string error;
  EXPECT_FALSE(receiver.Start(&error));
  EXPECT_NE(error.find("not a loopback address"), std::string::npos) << error;
  EXPECT_NE(error.find("192.168.1.10"), std::string::npos) << error;
}

TEST(UdpTransportRuleTest, SenderRefusesNonLoopbackHosts) {
  UdpSenderOptions options;
  options.host = "10.0.0.1";
  options.port = 20000;
  CannelloniUdpSender sender(options);
  std::string error;
  EXPECT_FALSE(sender.Open(&error));
  EXPECT_NE(error.find("not a loopback address"), std::string::npos) << error;
  EXPECT_FALSE(sender.Send(std::vector<CanFrame>{CanFrame{}}, &error));
  EXPECT_EQ(sender.datagrams_sent(), 0u);
}

TEST(UdpTransportRuleTest, HostNamesAreNotResolved) {
  UdpReceiverOptions options;
  options.host = "example.com";
  CannelloniUdpReceiver receiver(options);
  std::string error;
  EXPECT_FALSE(receiver.Start(&error));
  EXPECT_NE(error.find("not an IPv4 address"), std::string::npos) << error;
}

TEST(UdpTransportRuleTest, PortZeroPicksDistinctFreePorts) {
  CannelloniUdpReceiver a{UdpReceiverOptions{}};
  CannelloniUdpReceiver b{UdpReceiverOptions{}};
  std::string error;
  ASSERT_TRUE(a.Start(&error)) << error;
  ASSERT_TRUE(b.Start(&error)) << error;
  EXPECT_NE(a.bound_port(), 0);
  EXPECT_NE(a.bound_port(), b.bound_port());

  // A port in use is a clear bind error.
  UdpReceiverOptions taken;
  taken.port = a.bound_port();
  CannelloniUdpReceiver c(taken);
  EXPECT_FALSE(c.Start(&error));
  EXPECT_NE(error.find("bind"), std::string::npos) << error;
  a.Stop();
  b.Stop();
  a.Stop();  // idempotent
}

TEST(UdpTransportRuleTest, SenderNeedsAPort) {
  CannelloniUdpSender sender{UdpSenderOptions{}};
  std::string error;
  EXPECT_FALSE(sender.Open(&error));
  EXPECT_NE(error.find("port 0"), std::string::npos) << error;
}

}  // namespace
}  // namespace liftsim::io
