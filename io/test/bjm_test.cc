#include "liftsim/io/bjm.h"

#include <gtest/gtest.h>

#include "liftsim/io/candump_log.h"
#include "liftsim/io/j1939.h"

namespace liftsim::io {
namespace {

using Data = std::array<std::uint8_t, 8>;
constexpr Data kExample{0x10, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00};

BjmAxisFields Axis(std::uint8_t neutral, std::uint8_t negative, std::uint8_t positive,
                   std::uint16_t position) {
  BjmAxisFields a;
  a.neutral = neutral;
  a.negative = negative;
  a.positive = positive;
  a.position = position;
  return a;
}

TEST(BjmTest, DecodesTheReferenceExample) {
  // REFERENCE.md 3: X 50 % right, Y neutral, detents not available, button 1 pressed.
  TimedCanFrame timed;
  std::string error;
  ASSERT_TRUE(
      ParseCandumpLine("(1.000000) vcan0 0CFDD633#107D0100FF400000", &timed, nullptr, &error))
      << error;
  EXPECT_EQ(J1939Pgn(timed.frame.id), kPgnBjm1);
  JoystickReading r;
  ASSERT_EQ(DecodeBjm(timed.frame, &r), BjmDecodeStatus::kOk);
  EXPECT_TRUE(r.x_valid);
  EXPECT_DOUBLE_EQ(r.x, 0.5);
  EXPECT_TRUE(r.y_valid);
  EXPECT_EQ(r.y, 0.0);
  EXPECT_EQ(r.x_detent, kStatusNotAvailable);
  EXPECT_EQ(r.y_detent, kStatusNotAvailable);
  EXPECT_EQ(r.buttons[0], kStatusOn);
  for (std::size_t i = 1; i < 12; ++i)
    EXPECT_EQ(r.buttons[i], kStatusOff) << i;

  const BjmFields f = UnpackBjm(kExample);
  EXPECT_EQ(f.x, (BjmAxisFields{kStatusOff, kStatusOff, kStatusOn, 500, kStatusNotAvailable}));
  EXPECT_EQ(f.y, (BjmAxisFields{kStatusOn, kStatusOff, kStatusOff, 0, kStatusNotAvailable}));
}

TEST(BjmTest, EncodesTheReferenceExample) {
  BjmFields f = BjmFieldsFromAxes(0.5, 0.0);
  f.buttons[0] = kStatusOn;
  EXPECT_EQ(PackBjm(f), kExample);
  const CanFrame frame = EncodeBjmFrame(kPgnBjm1, 0x33, f);
  TimedCanFrame timed{frame, 1'000'000'000};
  EXPECT_EQ(FormatCandumpLine(timed, "vcan0"),
            "(0000000001.000000) vcan0 0CFDD633#107D0100FF400000");
}

TEST(BjmTest, ButtonPositions) {
  // Button n alone: the reference layout puts 4,3,2,1 at bits 40,42,44,46, and so on.
  const int bits[12] = {46, 44, 42, 40, 54, 52, 50, 48, 62, 60, 58, 56};
  for (int n = 1; n <= 12; ++n) {
    BjmFields f = BjmFieldsFromAxes(0, 0);
    f.buttons[static_cast<std::size_t>(n - 1)] = kStatusOn;
    const Data d = PackBjm(f);
    const int bit = bits[n - 1];
    for (int byte = 5; byte < 8; ++byte) {
      const std::uint8_t expected = byte == bit / 8 ? static_cast<std::uint8_t>(1 << (bit % 8)) : 0;
      EXPECT_EQ(d[static_cast<std::size_t>(byte)], expected) << "button " << n;
    }
    EXPECT_EQ(UnpackBjm(d), f) << "button " << n;
  }
}

TEST(BjmTest, PackUnpackRoundTripsAllFields) {
  std::uint32_t state = 99;
  const auto next = [&state](unsigned mod) {
    state = state * 1664525U + 1013904223U;
    return (state >> 8) % mod;
  };
  for (int i = 0; i < 2000; ++i) {
    BjmFields f;
    for (BjmAxisFields* a : {&f.x, &f.y}) {
      a->neutral = static_cast<std::uint8_t>(next(4));
      a->negative = static_cast<std::uint8_t>(next(4));
      a->positive = static_cast<std::uint8_t>(next(4));
      a->position = static_cast<std::uint16_t>(next(1024));
      a->detent = static_cast<std::uint8_t>(next(4));
    }
    for (auto& b : f.buttons)
      b = static_cast<std::uint8_t>(next(4));
    const Data d = PackBjm(f);
    EXPECT_EQ(d[4] & 0x0F, 0x0F);  // reserved bits sent as 1
    EXPECT_EQ(UnpackBjm(d), f);
  }
}

TEST(BjmTest, EdgePositions) {
  double v = 7.0;
  EXPECT_TRUE(InterpretBjmAxis(Axis(kStatusOn, kStatusOff, kStatusOff, 0), &v));
  EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(InterpretBjmAxis(Axis(kStatusOff, kStatusOff, kStatusOn, 1000), &v));
  EXPECT_EQ(v, 1.0);
  EXPECT_TRUE(InterpretBjmAxis(Axis(kStatusOff, kStatusOn, kStatusOff, 1000), &v));
  EXPECT_EQ(v, -1.0);
  EXPECT_TRUE(InterpretBjmAxis(Axis(kStatusOff, kStatusOn, kStatusOff, 1), &v));
  EXPECT_DOUBLE_EQ(v, -0.001);
  // 1001..1021 out of range, 1022 error, 1023 not available: no motion.
  for (std::uint16_t p : {1001, 1021, 1022, 1023}) {
    v = 7.0;
    EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOff, kStatusOff, kStatusOn, p), &v)) << p;
    EXPECT_EQ(v, 0.0) << p;
  }
}

TEST(BjmTest, InconsistentOrErrorStatusesMeanNoMotion) {
  double v = 7.0;
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOff, kStatusOn, kStatusOn, 500), &v));  // both on
  EXPECT_EQ(v, 0.0);
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOn, kStatusOn, kStatusOn, 0), &v));
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusError, kStatusOff, kStatusOn, 500), &v));
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOff, kStatusError, kStatusOn, 500), &v));
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOff, kStatusOff, kStatusError, 500), &v));
  EXPECT_EQ(v, 0.0);
  // A deflection with no direction on (off or not available) has no sign: no motion.
  EXPECT_FALSE(InterpretBjmAxis(Axis(kStatusOff, kStatusOff, kStatusOff, 500), &v));
  EXPECT_FALSE(InterpretBjmAxis(
      Axis(kStatusNotAvailable, kStatusNotAvailable, kStatusNotAvailable, 500), &v));
  // "Not available" on the neutral and unused direction bits is fine.
  EXPECT_TRUE(InterpretBjmAxis(Axis(kStatusNotAvailable, kStatusNotAvailable, kStatusOn, 250), &v));
  EXPECT_DOUBLE_EQ(v, 0.25);
}

TEST(BjmTest, AxesAreIndependent) {
  BjmFields f = BjmFieldsFromAxes(-0.3, 0.0);
  f.y.position = kBjmPositionError;
  const JoystickReading r = InterpretBjm(f);
  EXPECT_TRUE(r.x_valid);
  EXPECT_DOUBLE_EQ(r.x, -0.3);
  EXPECT_FALSE(r.y_valid);
  EXPECT_EQ(r.y, 0.0);
}

TEST(BjmTest, WrongLengthAndNonDataFramesAreNoMotion) {
  CanFrame f = EncodeBjmFrame(kPgnBjm1, 0x33, BjmFieldsFromAxes(1.0, 1.0));
  JoystickReading r;
  ASSERT_EQ(DecodeBjm(f, &r), BjmDecodeStatus::kOk);
  EXPECT_EQ(r.x, 1.0);
  for (std::uint8_t dlc : {0, 7}) {
    f.dlc = dlc;
    EXPECT_EQ(DecodeBjm(f, &r), BjmDecodeStatus::kWrongLength);
    EXPECT_FALSE(r.x_valid);
    EXPECT_FALSE(r.y_valid);
    EXPECT_EQ(r.x, 0.0);
    EXPECT_EQ(r.y, 0.0);
  }
  f.dlc = 8;
  f.remote = true;
  EXPECT_EQ(DecodeBjm(f, &r), BjmDecodeStatus::kNotDataFrame);
  EXPECT_EQ(r.x, 0.0);
}

TEST(BjmTest, FieldsFromAxesRoundAndClamp) {
  const BjmFields f = BjmFieldsFromAxes(2.0, -0.12345);
  EXPECT_EQ(f.x.position, 1000);
  EXPECT_EQ(f.x.positive, kStatusOn);
  EXPECT_EQ(f.x.negative, kStatusOff);
  EXPECT_EQ(f.x.neutral, kStatusOff);
  EXPECT_EQ(f.y.position, 123);
  EXPECT_EQ(f.y.negative, kStatusOn);
  const BjmFields tiny = BjmFieldsFromAxes(0.0004, 0.0);  // rounds to position 0: neutral
  EXPECT_EQ(tiny.x.position, 0);
  EXPECT_EQ(tiny.x.neutral, kStatusOn);
  EXPECT_EQ(tiny.x.positive, kStatusOff);
}

}  // namespace
}  // namespace liftsim::io
