// The network rule: everything liftsim sends with its default configuration stays on 127.0.0.1.
// A packet capture on every interface (tcpdump -i any) watches the DDS ports of the test's domain
// and the CAN tunnel's port while `liftsim run` publishes over DDS to a reader in this test and
// receives joystick frames; no captured packet may have a non-loopback source or destination,
// and the capture must have seen the loopback traffic (so it was really watching).

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "liftsim/hmi_bridge/dds_reader.h"
#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/udp_transport.h"
#include "subprocess.h"

namespace liftsim {
namespace {

int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

TEST(NetworkRule, DefaultConfigurationSendsOnlyOnLoopback) {
  ASSERT_EQ(geteuid(), 0) << "the capture needs root (as scripts/setup and CI run)";
  const int domain = testing::TestDomainId();
  const int port = testing::FreeUdpPort();
  // Cyclone's RTPS ports for a domain: 7400 + 250 * domain + [0, 250).
  const int lo = 7400 + 250 * domain;
  const std::string filter = "udp and (portrange " + std::to_string(lo) + "-" +
                             std::to_string(lo + 249) + " or port " + std::to_string(port) + ")";
  const std::string pcap =
      ::testing::TempDir() + "/liftsim_netrule_" + std::to_string(domain) + ".pcap";
  testing::ChildProcess capture({"/usr/bin/tcpdump", "-i", "any", "-n", "-U", "-w", pcap, filter});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // tcpdump is listening
  ASSERT_FALSE(capture.Exited()) << "tcpdump did not start";

  {
    hmi_bridge::DdsReader<liftsim_CraneState> reader(
        hmi_bridge::DdsDomainConfig{static_cast<std::uint32_t>(domain), ""});
    testing::ChildProcess sim({LIFTSIM_BINARY, "run", LIFTSIM_TEST_DATA "/crane_fast_stop.yaml",
                               "--duration", "3", "--can",
                               "udp://127.0.0.1:" + std::to_string(port), "--domain",
                               std::to_string(domain), "--no-status"});
    ASSERT_TRUE(reader.WaitForWriters(1, std::chrono::seconds(10)));
    io::UdpSenderOptions so;
    so.port = static_cast<std::uint16_t>(port);
    io::CannelloniUdpSender sender(so);
    std::string error;
    ASSERT_TRUE(sender.Open(&error)) << error;
    const io::CanFrame f = io::EncodeBjmFrame(io::kPgnBjm1, 0x33, io::BjmFieldsFromAxes(0.3, 0));
    for (int i = 0; i < 25; ++i) {
      ASSERT_TRUE(sender.Send({&f, 1}, &error)) << error;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const testing::ProcessResult run = sim.Wait(30.0);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_FALSE(reader.Take().empty());
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  capture.Signal(SIGINT);
  capture.Wait(10.0);

  const testing::ProcessResult all = testing::RunProcess({"/usr/bin/tcpdump", "-n", "-r", pcap});
  const testing::ProcessResult outside = testing::RunProcess(
      {"/usr/bin/tcpdump", "-n", "-r", pcap, "not (src net 127.0.0.0/8 and dst net 127.0.0.0/8)"});
  std::remove(pcap.c_str());
  EXPECT_GT(CountLines(all.out), 50) << "the capture saw no loopback traffic: " << all.err;
  EXPECT_EQ(CountLines(outside.out), 0) << "packets outside 127.0.0.1:\n" << outside.out;
}

}  // namespace
}  // namespace liftsim
