#include "liftsim/io/can_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

namespace liftsim::io {
namespace {

TEST(CanSourceTest, ParsesUdpSpecs) {
  const CanSpecResult r = ParseCanSpec("udp://127.0.0.1:20000");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.spec.kind, CanSpecKind::kUdp);
  EXPECT_EQ(r.spec.host, "127.0.0.1");
  EXPECT_EQ(r.spec.port, 20000);
  EXPECT_EQ(FormatCanSpec(r.spec), "udp://127.0.0.1:20000");
  EXPECT_TRUE(ParseCanSpec("udp://localhost:1").ok());
  EXPECT_TRUE(ParseCanSpec("udp://127.0.0.2:65535").ok());
  EXPECT_EQ(ParseCanSpec("udp://127.0.0.1:0").spec.port, 0);
}

TEST(CanSourceTest, UdpSpecMustBeLoopback) {
  const CanSpecResult r = ParseCanSpec("udp://192.168.0.5:20000");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error.rfind("CAN spec 'udp://192.168.0.5:20000': ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("not a loopback address"), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find('\n'), std::string::npos);
  CanSpecOptions explicit_ok;
  explicit_ok.allow_non_loopback = true;
  EXPECT_TRUE(ParseCanSpec("udp://192.168.0.5:20000", explicit_ok).ok());
}

TEST(CanSourceTest, BadSpecsNameTheSpec) {
  for (const char* bad : {"udp://127.0.0.1", "udp://127.0.0.1:", "udp://127.0.0.1:65536",
                          "udp://127.0.0.1:20000/x", "udp://:20000", "candump:", "can:",
                          "can:a_name_that_is_too_long", "tcp://127.0.0.1:1", "vcan0", ""}) {
    const CanSpecResult r = ParseCanSpec(bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error.rfind("CAN spec '" + std::string(bad) + "': ", 0), 0u) << r.error;
  }
  EXPECT_NE(ParseCanSpec("vcan0").error.find("udp://127.0.0.1:PORT, candump:FILE or can:IFACE"),
            std::string::npos);
}

TEST(CanSourceTest, ParsesCandumpAndCanSpecs) {
  const CanSpecResult log = ParseCanSpec("candump:/data/run 1.log");
  ASSERT_TRUE(log.ok()) << log.error;
  EXPECT_EQ(log.spec.kind, CanSpecKind::kCandump);
  EXPECT_EQ(log.spec.path, "/data/run 1.log");
  const CanSpecResult can = ParseCanSpec("can:vcan0");
  ASSERT_TRUE(can.ok()) << can.error;
  EXPECT_EQ(can.spec.kind, CanSpecKind::kSocketCan);
  EXPECT_EQ(can.spec.iface, "vcan0");
  EXPECT_EQ(FormatCanSpec(can.spec), "can:vcan0");
}

TEST(CanSourceTest, OpensAUdpSourceAndReceives) {
  std::string error;
  const CanSpecResult r = ParseCanSpec("udp://127.0.0.1:0");
  ASSERT_TRUE(r.ok());
  std::unique_ptr<CanSource> source = CanSource::Open(r.spec, {}, &error);
  ASSERT_NE(source, nullptr) << error;
  ASSERT_NE(source->udp(), nullptr);
  EXPECT_EQ(source->log(), nullptr);

  UdpSenderOptions options;
  options.port = source->udp()->bound_port();
  CannelloniUdpSender sender(options);
  ASSERT_TRUE(sender.Open(&error)) << error;
  const CanFrame frame =
      MakeExtendedFrame(0x0CFDD633, {0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00});
  ASSERT_TRUE(sender.Send(std::vector<CanFrame>{frame}, &error)) << error;
  TimedCanFrame got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!source->Next(0, &got) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(got.frame, frame);
}

TEST(CanSourceTest, OpensACandumpLog) {
  char path[] = "/tmp/liftsim_can_source_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  {
    std::ofstream out(path);
    out << "(100.000000) vcan0 0CFDD633#107D0100FF400000\n"
        << "(100.050000) vcan0 0CFDD633#107D0100FF400000\n";
  }
  std::string error;
  CanSpec spec;
  spec.kind = CanSpecKind::kCandump;
  spec.path = path;
  std::unique_ptr<CanSource> source = CanSource::Open(spec, {}, &error);
  std::remove(path);  // loaded whole at Open
  ASSERT_NE(source, nullptr) << error;
  ASSERT_NE(source->log(), nullptr);
  EXPECT_EQ(source->log()->size(), 2u);
  TimedCanFrame f;
  EXPECT_TRUE(source->Next(0, &f));
  EXPECT_FALSE(source->Next(49'999'999, &f));
  EXPECT_TRUE(source->Next(50'000'000, &f));
}

TEST(CanSourceTest, OpenErrorsNameTheSource) {
  std::string error;
  CanSpec log;
  log.kind = CanSpecKind::kCandump;
  log.path = "/nonexistent/joystick.log";
  EXPECT_EQ(CanSource::Open(log, {}, &error), nullptr);
  EXPECT_EQ(error.rfind("CAN source candump:/nonexistent/joystick.log: ", 0), 0u) << error;

  CanSpec can;
  can.kind = CanSpecKind::kSocketCan;
  can.iface = "liftsim_nope0";
  EXPECT_EQ(CanSource::Open(can, {}, &error), nullptr);
  EXPECT_EQ(error, "CAN source can:liftsim_nope0: no such CAN interface liftsim_nope0");

  CanSpec udp;
  udp.kind = CanSpecKind::kUdp;
  udp.host = "10.1.1.1";
  EXPECT_EQ(CanSource::Open(udp, {}, &error), nullptr);
  EXPECT_NE(error.find("not a loopback address"), std::string::npos) << error;
}

}  // namespace
}  // namespace liftsim::io
