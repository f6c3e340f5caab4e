#include "liftsim/io/socketcan.h"

#include <gtest/gtest.h>

#include "liftsim/io/j1939.h"

namespace liftsim::io {
namespace {

TEST(SocketCanTest, FiltersMatchPgnsOnExtendedFramesOnly) {
  const auto filters = SocketCanPgnFilters({kPgnBjm1, kPgnBjm2, 0xEA00});
  ASSERT_EQ(filters.size(), 3u);
  EXPECT_EQ(filters[0].first, 0x80FDD600U);
  EXPECT_EQ(filters[0].second, 0x83FFFF00U);  // 0x03FFFF00 | CAN_EFF_FLAG
  EXPECT_EQ(filters[1].first, 0x80FDD800U);
  // PDU1 (PF < 240): PS is the destination address, so it is not part of the match.
  EXPECT_EQ(filters[2].first, 0x80EA0000U);
  EXPECT_EQ(filters[2].second, 0x83FF0000U);
  // The kernel's rule (rx & mask) == (id & mask): any priority and source address of BJM1.
  for (std::uint32_t rx : {0x8CFDD633U, 0x98FDD6FEU, 0x80FDD600U}) {
    EXPECT_EQ(rx & filters[0].second, filters[0].first & filters[0].second) << std::hex << rx;
  }
  // Not BJM1: another PGN, or a standard frame.
  for (std::uint32_t rx : {0x8CFDD833U, 0x000006D6U}) {
    EXPECT_NE(rx & filters[0].second, filters[0].first & filters[0].second) << std::hex << rx;
  }
}

TEST(SocketCanTest, MissingInterfaceIsNamed) {
  SocketCanOptions options;
  options.iface = "liftsim_nope0";
  SocketCanReceiver receiver(options);
  std::string error;
  EXPECT_FALSE(receiver.Start(&error));
  EXPECT_EQ(error, "no such CAN interface liftsim_nope0");
}

// The loopback interface exists everywhere. On a kernel without CAN (this machine, CI) the
// socket cannot be created; on one with CAN, lo is refused as not a CAN interface. The real
// SocketCAN receive test (vcan under qemu) is a separate, later test.
TEST(SocketCanTest, KernelWithoutCanOrNonCanInterfaceIsAClearError) {
  SocketCanOptions options;
  options.iface = "lo";
  options.pgns = {kPgnBjm1};
  SocketCanReceiver receiver(options);
  std::string error;
  EXPECT_FALSE(receiver.Start(&error));
  const bool no_kernel_support =
      error.rfind("SocketCAN is not supported by this kernel (", 0) == 0 && error.back() == ')';
  const bool not_can = error == "lo is not a CAN interface";
  EXPECT_TRUE(no_kernel_support || not_can) << error;
  receiver.Stop();  // harmless when not started
}

TEST(SocketCanTest, BadInterfaceNames) {
  for (const char* name : {"", "a_name_that_is_too_long", "can/0"}) {
    SocketCanOptions options;
    options.iface = name;
    SocketCanReceiver receiver(options);
    std::string error;
    EXPECT_FALSE(receiver.Start(&error));
    EXPECT_NE(error.find("bad CAN interface name"), std::string::npos) << error;
  }
}

TEST(SocketCanTest, TooManyFilters) {
  SocketCanOptions options;
  options.iface = "lo";
  options.pgns.assign(513, kPgnBjm1);
  SocketCanReceiver receiver(options);
  std::string error;
  EXPECT_FALSE(receiver.Start(&error));
  EXPECT_NE(error.find("at most 512"), std::string::npos) << error;
}

}  // namespace
}  // namespace liftsim::io
