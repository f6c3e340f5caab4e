#include "liftsim/io/cannelloni.h"

#include <gtest/gtest.h>

#include <vector>

namespace liftsim::io {
namespace {

using Bytes = std::vector<std::uint8_t>;

CanFrame Bjm1Example() {
  return MakeExtendedFrame(0x0CFDD633, {0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00});
}

TEST(CannelloniTest, EncodesTheWireFormat) {
  CanFrame standard;
  standard.id = 0x123;
  standard.dlc = 2;
  standard.data[0] = 0xAB;
  standard.data[1] = 0xCD;
  const std::vector<CanFrame> frames{Bjm1Example(), standard};
  const Bytes expected{2,    0,    7,    0x00, 0x02,                    // header
                       0x8C, 0xFD, 0xD6, 0x33, 8,                       // BJM1 id, len
                       0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00,  // data
                       0x00, 0x00, 0x01, 0x23, 2,    0xAB, 0xCD};       // standard
  EXPECT_EQ(EncodeCannelloni(7, frames), expected);
}

TEST(CannelloniTest, RoundTripKeepsFlagsAndData) {
  CanFrame remote;
  remote.id = 0x18EAFF00;
  remote.extended = true;
  remote.remote = true;
  remote.dlc = 3;  // requested length; no data bytes on the wire
  CanFrame error = FrameFromLinuxCanId(kCanErrFlag | 0x4);
  error.dlc = 8;
  error.data = {0, 4, 0, 0, 0, 0, 0, 0};
  CanFrame empty;
  empty.id = 0x7FF;
  const std::vector<CanFrame> frames{Bjm1Example(), remote, error, empty};
  const Bytes datagram = EncodeCannelloni(200, frames);
  EXPECT_EQ(datagram.size(), 5u + 13 + 5 + 13 + 5);
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  ASSERT_TRUE(result.ok()) << result.error_message;
  EXPECT_EQ(result.seq, 200);
  EXPECT_EQ(result.declared_count, 4);
  EXPECT_EQ(result.frames, frames);
  EXPECT_EQ(result.rejected_frames, 0);
}

TEST(CannelloniTest, EmptyDatagramIsValid) {
  const CannelloniDecodeResult result = DecodeCannelloni(Bytes{2, 0, 0, 0, 0});
  EXPECT_TRUE(result.ok());
  EXPECT_TRUE(result.frames.empty());
}

TEST(CannelloniTest, ShortHeaderIsAnError) {
  for (std::size_t n = 0; n < 5; ++n) {
    const Bytes datagram(n, 2);
    const CannelloniDecodeResult result = DecodeCannelloni(datagram);
    EXPECT_EQ(result.error, CannelloniError::kTruncatedHeader) << n;
    EXPECT_FALSE(result.error_message.empty());
  }
}

TEST(CannelloniTest, WrongVersionAndOpcodeAreErrors) {
  const CannelloniDecodeResult v1 = DecodeCannelloni(Bytes{1, 0, 0, 0, 0});
  EXPECT_EQ(v1.error, CannelloniError::kWrongVersion);
  EXPECT_NE(v1.error_message.find("version 1"), std::string::npos) << v1.error_message;
  const CannelloniDecodeResult ack = DecodeCannelloni(Bytes{2, 1, 0, 0, 0});
  EXPECT_EQ(ack.error, CannelloniError::kWrongOpcode);
  EXPECT_NE(ack.error_message.find("opcode 1"), std::string::npos) << ack.error_message;
}

TEST(CannelloniTest, EveryTruncationIsReportedAndKeepsEarlierFrames) {
  const std::vector<CanFrame> frames{Bjm1Example(), Bjm1Example()};
  const Bytes full = EncodeCannelloni(0, frames);
  ASSERT_EQ(full.size(), 5u + 2 * 13);
  for (std::size_t n = 5; n < full.size(); ++n) {
    const Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    const CannelloniDecodeResult result = DecodeCannelloni(cut);
    EXPECT_EQ(result.error, CannelloniError::kTruncatedFrame) << n;
    EXPECT_EQ(result.frames.size(), n >= 18 ? 1u : 0u) << n;
  }
}

TEST(CannelloniTest, CountLargerThanTheFramesIsTruncation) {
  Bytes datagram = EncodeCannelloni(0, std::vector<CanFrame>{Bjm1Example()});
  datagram[4] = 2;  // announce two frames, carry one
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  EXPECT_EQ(result.error, CannelloniError::kTruncatedFrame);
  EXPECT_NE(result.error_message.find("frame 1 of 2"), std::string::npos) << result.error_message;
  EXPECT_EQ(result.frames.size(), 1u);
}

TEST(CannelloniTest, CountSmallerThanTheFramesIsTrailingBytes) {
  Bytes datagram = EncodeCannelloni(0, std::vector<CanFrame>{Bjm1Example(), Bjm1Example()});
  datagram[4] = 1;
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  EXPECT_EQ(result.error, CannelloniError::kTrailingBytes);
  EXPECT_NE(result.error_message.find("13 bytes"), std::string::npos) << result.error_message;
  EXPECT_EQ(result.frames.size(), 1u);
}

TEST(CannelloniTest, CanFdFramesAreRejectedFrameByFrame) {
  // Frame 0: CAN FD (len 0x80 | 12, flags byte, 12 data bytes); frame 1: classic.
  Bytes datagram{2, 0, 5, 0, 2, 0x8C, 0xFD, 0xD6, 0x33, 0x80 | 12, 0x01};
  for (int i = 0; i < 12; ++i)
    datagram.push_back(static_cast<std::uint8_t>(i));
  const Bytes classic = EncodeCannelloni(0, std::vector<CanFrame>{Bjm1Example()});
  datagram.insert(datagram.end(), classic.begin() + 5, classic.end());
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  EXPECT_TRUE(result.ok()) << result.error_message;
  EXPECT_EQ(result.rejected_frames, 1);
  ASSERT_EQ(result.rejections.size(), 1u);
  EXPECT_NE(result.rejections[0].find("frame 0"), std::string::npos) << result.rejections[0];
  EXPECT_NE(result.rejections[0].find("CAN FD"), std::string::npos) << result.rejections[0];
  ASSERT_EQ(result.frames.size(), 1u);
  EXPECT_EQ(result.frames[0], Bjm1Example());
}

TEST(CannelloniTest, ClassicLengthAboveEightIsRejected) {
  Bytes datagram{2, 0, 0, 0, 1, 0x00, 0x00, 0x01, 0x23, 9};
  for (int i = 0; i < 9; ++i)
    datagram.push_back(0xEE);
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  EXPECT_TRUE(result.ok()) << result.error_message;
  EXPECT_EQ(result.rejected_frames, 1);
  EXPECT_NE(result.rejections.at(0).find("length 9"), std::string::npos);
  EXPECT_TRUE(result.frames.empty());
}

TEST(CannelloniTest, RejectionReasonsAreBounded) {
  Bytes datagram{2, 0, 0, 0x01, 0x00};  // 256 frames, all CAN FD with no data
  for (int i = 0; i < 256; ++i) {
    for (std::uint8_t b : {0x80, 0, 0, 0, 0x80, 0})
      datagram.push_back(b);
  }
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  EXPECT_TRUE(result.ok()) << result.error_message;
  EXPECT_EQ(result.rejected_frames, 256);
  EXPECT_EQ(result.rejections.size(), CannelloniDecodeResult::kMaxReasons);
}

TEST(CannelloniTest, RemoteFramesCarryNoDataOnTheWire) {
  // A remote frame with len 8 followed directly by the next frame's id.
  const Bytes datagram{2, 0, 0, 0, 2, 0x40, 0x00, 0x01, 0x23, 8, 0x00, 0x00, 0x04, 0x56, 1, 0x99};
  const CannelloniDecodeResult result = DecodeCannelloni(datagram);
  ASSERT_TRUE(result.ok()) << result.error_message;
  ASSERT_EQ(result.frames.size(), 2u);
  EXPECT_TRUE(result.frames[0].remote);
  EXPECT_EQ(result.frames[0].dlc, 8);
  EXPECT_EQ(result.frames[0].data, (std::array<std::uint8_t, 8>{}));
  EXPECT_EQ(result.frames[1].id, 0x456U);
  EXPECT_EQ(result.frames[1].data[0], 0x99);
}

TEST(CannelloniTest, ReusedResultIsCleared) {
  CannelloniDecodeResult result;
  DecodeCannelloni(Bytes{1, 0, 0, 0, 0}, &result);
  EXPECT_FALSE(result.ok());
  const Bytes good = EncodeCannelloni(3, std::vector<CanFrame>{Bjm1Example()});
  DecodeCannelloni(good, &result);
  EXPECT_TRUE(result.ok());
  EXPECT_TRUE(result.error_message.empty());
  EXPECT_EQ(result.frames.size(), 1u);
}

TEST(CannelloniTest, RandomBytesNeverCrash) {
  // A deterministic pseudo-random byte stream; every outcome must be a clean result.
  std::uint32_t state = 12345;
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes datagram(static_cast<std::size_t>(trial % 64));
    for (auto& b : datagram) {
      state = state * 1664525U + 1013904223U;
      b = static_cast<std::uint8_t>(state >> 24);
    }
    if (datagram.size() >= 2) {
      datagram[0] = 2;
      datagram[1] = 0;
    }
    const CannelloniDecodeResult result = DecodeCannelloni(datagram);
    EXPECT_EQ(result.ok(), result.error_message.empty());
    EXPECT_LE(result.frames.size(), result.declared_count);
  }
}

}  // namespace
}  // namespace liftsim::io
