#include "liftsim/io/candump_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace liftsim::io {
namespace {

TimedCanFrame ParseOk(std::string_view line, std::string* iface = nullptr) {
  TimedCanFrame frame;
  std::string error;
  EXPECT_TRUE(ParseCandumpLine(line, &frame, iface, &error)) << line << ": " << error;
  return frame;
}

std::string ParseError(std::string_view line) {
  TimedCanFrame frame;
  std::string error;
  EXPECT_FALSE(ParseCandumpLine(line, &frame, nullptr, &error)) << line;
  return error;
}

TEST(CandumpLogTest, ParsesARealCandumpLine) {
  std::string iface;
  const TimedCanFrame f = ParseOk("(1699999999.123456) vcan0 0CFDD633#107D0100FF400000", &iface);
  EXPECT_EQ(iface, "vcan0");
  EXPECT_EQ(f.time_ns, 1699999999123456000LL);
  EXPECT_EQ(f.frame.id, 0x0CFDD633U);
  EXPECT_TRUE(f.frame.extended);
  EXPECT_FALSE(f.frame.remote);
  EXPECT_EQ(f.frame.dlc, 8);
  EXPECT_EQ(f.frame.data, (std::array<std::uint8_t, 8>{0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0, 0}));
}

TEST(CandumpLogTest, ParsesStandardRemoteAndEmptyFrames) {
  const TimedCanFrame standard = ParseOk("(0000000001.000001) can0 123#DEADBEEF");
  EXPECT_EQ(standard.time_ns, 1000001000);
  EXPECT_FALSE(standard.frame.extended);
  EXPECT_EQ(standard.frame.id, 0x123U);
  EXPECT_EQ(standard.frame.dlc, 4);
  EXPECT_EQ(standard.frame.data[3], 0xEF);

  const TimedCanFrame remote = ParseOk("(1.000000) can0 7FF#R");
  EXPECT_TRUE(remote.frame.remote);
  EXPECT_EQ(remote.frame.dlc, 0);
  const TimedCanFrame remote3 = ParseOk("(1.000000) can0 18EAFF00#R3");
  EXPECT_TRUE(remote3.frame.remote);
  EXPECT_TRUE(remote3.frame.extended);
  EXPECT_EQ(remote3.frame.dlc, 3);

  const TimedCanFrame empty = ParseOk("(1.000000) can0 000#");
  EXPECT_EQ(empty.frame.dlc, 0);
  const TimedCanFrame lower = ParseOk("(1.000000) can0 0cfdd633#ab.cd");
  EXPECT_EQ(lower.frame.id, 0x0CFDD633U);
  EXPECT_EQ(lower.frame.dlc, 2);
  EXPECT_EQ(lower.frame.data[1], 0xCD);
}

TEST(CandumpLogTest, ParsesErrorFramesAndDirectionSuffix) {
  const TimedCanFrame error = ParseOk("(1.000000) can0 20000004#0004000000000000");
  EXPECT_TRUE(error.frame.error);
  EXPECT_FALSE(error.frame.extended);
  EXPECT_EQ(error.frame.id, 0x4U);
  EXPECT_EQ(ParseOk("(1.000000) can0 123#11 R").frame.dlc, 1);
  EXPECT_EQ(ParseOk("(1.000000) can0 123#11 T").frame.dlc, 1);
}

TEST(CandumpLogTest, RejectsCanFdWithAClearMessage) {
  const std::string error = ParseError("(1.000000) can0 0CFDD633##1112233445566778899AA");
  EXPECT_NE(error.find("CAN FD"), std::string::npos) << error;
  EXPECT_NE(error.find("not supported"), std::string::npos) << error;
}

TEST(CandumpLogTest, RejectsMalformedLines) {
  EXPECT_NE(ParseError("1.000000 can0 123#11").find("time stamp"), std::string::npos);
  EXPECT_NE(ParseError("(1.0) can0 123#11").find("6 digits"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000)").find("expected"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 12#11").find("3 hex digits"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 1234#11").find("3 hex digits"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 800#11").find("larger than 7FF"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 1G3#11").find("not hexadecimal"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 123#1").find("hex digits"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 123#112233445566778899").find("longer than 8"),
            std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 123#1122334455667788_B").find("len8_dlc"),
            std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 123#R9").find("remote"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 12311").find("<id>#<data>"), std::string::npos);
  EXPECT_NE(ParseError("(1.000000) can0 123#11 X").find("unexpected"), std::string::npos);
}

TEST(CandumpLogTest, FormatsLikeCandump) {
  TimedCanFrame f;
  f.time_ns = 1699999999123456789LL;  // sub-microsecond part is truncated
  f.frame = MakeExtendedFrame(0x0CFDD633, {0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00});
  EXPECT_EQ(FormatCandumpLine(f, "vcan0"), "(1699999999.123456) vcan0 0CFDD633#107D0100FF400000");

  TimedCanFrame standard;
  standard.time_ns = 2'000'001'000;
  standard.frame.id = 0x12;
  standard.frame.dlc = 1;
  standard.frame.data[0] = 0x0A;
  EXPECT_EQ(FormatCandumpLine(standard, "can0"), "(0000000002.000001) can0 012#0A");

  TimedCanFrame remote;
  remote.frame.id = 0x7FF;
  remote.frame.remote = true;
  EXPECT_EQ(FormatCandumpLine(remote, "can0"), "(0000000000.000000) can0 7FF#R");
  remote.frame.dlc = 4;
  EXPECT_EQ(FormatCandumpLine(remote, "can0"), "(0000000000.000000) can0 7FF#R4");

  TimedCanFrame error;
  error.frame = FrameFromLinuxCanId(kCanErrFlag | 0x4);
  error.frame.dlc = 2;
  EXPECT_EQ(FormatCandumpLine(error, "can0"), "(0000000000.000000) can0 20000004#0000");
}

TEST(CandumpLogTest, FormatThenParseRoundTrips) {
  std::uint32_t state = 7;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state;
  };
  for (int i = 0; i < 1000; ++i) {
    TimedCanFrame f;
    f.time_ns = static_cast<std::int64_t>(next() % 2'000'000'000U) * 1'000'000 +
                static_cast<std::int64_t>(next() % 1000) * 1000;  // whole microseconds
    const std::uint32_t kind = next() % 4;
    f.frame.extended = kind != 0;
    f.frame.id = next() & (f.frame.extended ? kCanEffMask : kCanSffMask);
    f.frame.remote = kind == 3;
    f.frame.dlc = static_cast<std::uint8_t>(next() % 9);
    if (!f.frame.remote) {
      for (std::uint8_t b = 0; b < f.frame.dlc; ++b) {
        f.frame.data[b] = static_cast<std::uint8_t>(next());
      }
    }
    const std::string line = FormatCandumpLine(f, "vcan0");
    std::string iface;
    EXPECT_EQ(ParseOk(line, &iface), f) << line;
    EXPECT_EQ(iface, "vcan0");
  }
}

TEST(CandumpLogTest, TextSkipsBlankAndCommentLines) {
  const CandumpLog log = ParseCandumpText(
      "# recorded on the bench\n"
      "(1.000000) vcan0 0CFDD633#107D0100FF400000\n"
      "\n"
      "   \r\n"
      "(1.020000) vcan0 0CFDD633#107D0100FF400000\r\n",
      "test.log");
  ASSERT_TRUE(log.ok()) << log.error;
  ASSERT_EQ(log.frames.size(), 2u);
  EXPECT_EQ(log.frames[1].time_ns - log.frames[0].time_ns, 20'000'000);
}

TEST(CandumpLogTest, ErrorsNameFileAndLine) {
  const CandumpLog log = ParseCandumpText(
      "(1.000000) vcan0 123#11\n"
      "(1.010000) vcan0 123#11\n"
      "(1.020000) vcan0 123##0112\n",
      "joystick.log");
  EXPECT_FALSE(log.ok());
  EXPECT_TRUE(log.frames.empty());
  EXPECT_EQ(log.error.rfind("joystick.log:3: ", 0), 0u) << log.error;
  EXPECT_NE(log.error.find("CAN FD"), std::string::npos) << log.error;
}

TEST(CandumpLogTest, LoadsAFile) {
  char path[] = "/tmp/liftsim_candump_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  {
    std::ofstream out(path);
    out << "(1699999999.123456) vcan0 0CFDD633#107D0100FF400000\n"
        << "(1699999999.143456) vcan0 0CFDD633#107D0100FF400000\n"
        << "(1699999999.163456) vcan0 0CFDD633#107D0100FF40000\n";
  }
  const CandumpLog bad = LoadCandumpLog(path);
  EXPECT_EQ(bad.error.rfind(std::string(path) + ":3: ", 0), 0u) << bad.error;
  {
    std::ofstream out(path);
    out << "(1699999999.123456) vcan0 0CFDD633#107D0100FF400000\n"
        << "(1699999999.143456) vcan0 0CFDD633#107D0100FF400000";  // no final newline
  }
  const CandumpLog good = LoadCandumpLog(path);
  ASSERT_TRUE(good.ok()) << good.error;
  EXPECT_EQ(good.frames.size(), 2u);
  std::remove(path);

  const CandumpLog missing = LoadCandumpLog("/nonexistent/liftsim.log");
  EXPECT_NE(missing.error.find("/nonexistent/liftsim.log"), std::string::npos);
  EXPECT_NE(missing.error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace liftsim::io
