#include "liftsim/io/can_frame.h"

#include <gtest/gtest.h>

namespace liftsim::io {
namespace {

TEST(CanFrameTest, FlagValuesMatchLinux) {
  // The values of <linux/can.h>; socketcan.cc also checks them with a static_assert.
  EXPECT_EQ(kCanEffFlag, 0x80000000U);
  EXPECT_EQ(kCanRtrFlag, 0x40000000U);
  EXPECT_EQ(kCanErrFlag, 0x20000000U);
  EXPECT_EQ(kCanSffMask, 0x7FFU);
  EXPECT_EQ(kCanEffMask, 0x1FFFFFFFU);
}

TEST(CanFrameTest, ExtendedIdRoundTrip) {
  CanFrame frame;
  frame.id = 0x0CFDD633;
  frame.extended = true;
  EXPECT_EQ(ToLinuxCanId(frame), 0x8CFDD633U);
  const CanFrame back = FrameFromLinuxCanId(0x8CFDD633U);
  EXPECT_EQ(back.id, 0x0CFDD633U);
  EXPECT_TRUE(back.extended);
  EXPECT_FALSE(back.remote);
  EXPECT_FALSE(back.error);
}

TEST(CanFrameTest, StandardRemoteId) {
  CanFrame frame;
  frame.id = 0x123;
  frame.remote = true;
  EXPECT_EQ(ToLinuxCanId(frame), 0x40000123U);
  const CanFrame back = FrameFromLinuxCanId(0x40000123U);
  EXPECT_EQ(back.id, 0x123U);
  EXPECT_FALSE(back.extended);
  EXPECT_TRUE(back.remote);
}

TEST(CanFrameTest, StandardIdIsMaskedTo11Bits) {
  CanFrame frame;
  frame.id = 0xFFFF;  // out of range for a standard frame
  EXPECT_EQ(ToLinuxCanId(frame), 0x7FFU);
  EXPECT_EQ(FrameFromLinuxCanId(0x00000FFFU).id, 0x7FFU);
}

TEST(CanFrameTest, ErrorFrameKeepsErrorClass) {
  const CanFrame frame = FrameFromLinuxCanId(kCanErrFlag | 0x40);  // CAN_ERR_BUSOFF
  EXPECT_TRUE(frame.error);
  EXPECT_FALSE(frame.extended);
  EXPECT_EQ(frame.id, 0x40U);
  EXPECT_EQ(ToLinuxCanId(frame), kCanErrFlag | 0x40);
}

TEST(CanFrameTest, MakeExtendedFrameClampsDlcAndZeroesTheRest) {
  const std::array<std::uint8_t, 8> data{1, 2, 3, 4, 5, 6, 7, 8};
  const CanFrame three = MakeExtendedFrame(0x0CFDD633, data, 3);
  EXPECT_EQ(three.dlc, 3);
  EXPECT_EQ(three.data, (std::array<std::uint8_t, 8>{1, 2, 3, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(three.extended);
  EXPECT_EQ(MakeExtendedFrame(0x1, data, 12).dlc, 8);
  EXPECT_EQ(MakeExtendedFrame(0xFFFFFFFF, data).id, kCanEffMask);
}

}  // namespace
}  // namespace liftsim::io
