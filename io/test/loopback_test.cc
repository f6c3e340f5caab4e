#include "liftsim/io/loopback.h"

#include <gtest/gtest.h>

namespace liftsim::io {
namespace {

TEST(LoopbackTest, ParsesDottedQuads) {
  EXPECT_EQ(ParseIpv4("127.0.0.1"), 0x7F000001U);
  EXPECT_EQ(ParseIpv4("10.1.2.3"), 0x0A010203U);
  EXPECT_EQ(ParseIpv4("255.255.255.255"), 0xFFFFFFFFU);
  EXPECT_EQ(ParseIpv4("localhost"), 0x7F000001U);
}

TEST(LoopbackTest, RejectsMalformedAddresses) {
  for (const char* bad : {"", "127.0.0", "127.0.0.1.", "127.0.0.256", "127.0.0.0001", "a.b.c.d",
                          "127.0.0.1 ", " 127.0.0.1", "127..0.1", "example.com", "::1"}) {
    EXPECT_FALSE(ParseIpv4(bad).has_value()) << bad;
  }
}

TEST(LoopbackTest, LoopbackNetworkIs127Slash8) {
  EXPECT_TRUE(IsLoopbackIpv4(0x7F000001U));
  EXPECT_TRUE(IsLoopbackIpv4(0x7FFFFFFEU));
  EXPECT_FALSE(IsLoopbackIpv4(0x80000001U));
  EXPECT_FALSE(IsLoopbackIpv4(0x00000000U));
  EXPECT_FALSE(IsLoopbackIpv4(0xC0A80001U));
}

TEST(LoopbackTest, FormatsAddresses) {
  EXPECT_EQ(FormatIpv4(0x7F000001U), "127.0.0.1");
}

TEST(LoopbackTest, CheckUdpHostEnforcesTheNetworkRule) {
  EXPECT_EQ(CheckUdpHost("127.0.0.1", false), "");
  EXPECT_EQ(CheckUdpHost("127.1.2.3", false), "");
  EXPECT_EQ(CheckUdpHost("localhost", false), "");
  const std::string refused = CheckUdpHost("192.168.1.10", false);
  EXPECT_NE(refused.find("not a loopback address"), std::string::npos) << refused;
  EXPECT_NE(refused.find("192.168.1.10"), std::string::npos) << refused;
  EXPECT_EQ(CheckUdpHost("192.168.1.10", true), "");
  EXPECT_NE(CheckUdpHost("can0", true).find("not an IPv4 address"), std::string::npos);
}

}  // namespace
}  // namespace liftsim::io
