#include "liftsim/io/j1939.h"

#include <gtest/gtest.h>

namespace liftsim::io {
namespace {

TEST(J1939Test, DecomposesTheBjm1ExampleId) {
  constexpr std::uint32_t id = 0x0CFDD633;
  static_assert(J1939Priority(id) == 3);
  static_assert(J1939Pgn(id) == kPgnBjm1);
  static_assert(J1939SourceAddress(id) == 0x33);
  static_assert(J1939DestinationAddress(id) == kJ1939GlobalAddress);
  EXPECT_EQ(J1939Id(3, kPgnBjm1, 0x33), id);
}

TEST(J1939Test, PgnConstants) {
  EXPECT_EQ(kPgnBjm1, 64982U);
  EXPECT_EQ(kPgnEjm1, 64983U);
  EXPECT_EQ(kPgnBjm2, 64984U);
  EXPECT_EQ(kPgnBjm3, 64986U);
  EXPECT_STREQ(JoystickPgnName(kPgnBjm2), "BJM2");
  EXPECT_EQ(JoystickPgnName(0xFEF1), nullptr);
}

TEST(J1939Test, Pdu1PgnExcludesTheDestinationAddress) {
  // Request PGN 0xEA00 to destination 0x21 from 0xF9, priority 6: id 0x18EA21F9.
  constexpr std::uint32_t id = 0x18EA21F9;
  EXPECT_FALSE(J1939IsPdu2(0xEA00));
  EXPECT_EQ(J1939Pgn(id), 0xEA00U);
  EXPECT_EQ(J1939DestinationAddress(id), 0x21);
  EXPECT_EQ(J1939Id(6, 0xEA00, 0xF9, 0x21), id);
  EXPECT_EQ(J1939PgnMask(0xEA00), 0x03FF0000U);
  EXPECT_TRUE(J1939MatchesPgn(id, 0xEA00));
  EXPECT_TRUE(J1939MatchesPgn(0x18EAFFF9, 0xEA00));
}

TEST(J1939Test, MatchingIgnoresPriorityAndSourceAddress) {
  EXPECT_EQ(J1939PgnMask(kPgnBjm1), 0x03FFFF00U);
  for (std::uint8_t prio = 0; prio < 8; ++prio) {
    for (int sa : {0x00, 0x33, 0x80, 0xFE}) {
      const std::uint32_t id = J1939Id(prio, kPgnBjm1, static_cast<std::uint8_t>(sa));
      EXPECT_TRUE(J1939MatchesPgn(id, kPgnBjm1)) << std::hex << id;
      EXPECT_FALSE(J1939MatchesPgn(id, kPgnBjm2)) << std::hex << id;
      EXPECT_FALSE(J1939MatchesPgn(id, kPgnEjm1)) << std::hex << id;
    }
  }
  // The data page bit is part of the PGN.
  EXPECT_FALSE(J1939MatchesPgn(0x0DFDD633, kPgnBjm1));
  EXPECT_EQ(J1939Pgn(0x0DFDD633), 0x1FDD6U);
}

TEST(J1939Test, J1939FramesAreExtendedDataFrames) {
  CanFrame f = MakeExtendedFrame(0x0CFDD633, {});
  EXPECT_TRUE(IsJ1939Frame(f));
  f.remote = true;
  EXPECT_FALSE(IsJ1939Frame(f));
  CanFrame standard;
  standard.id = 0x6D6;
  EXPECT_FALSE(IsJ1939Frame(standard));
}

}  // namespace
}  // namespace liftsim::io
