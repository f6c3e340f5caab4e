#include "liftsim/replay/crc32.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace liftsim::replay {
namespace {

// Bit-at-a-time reference, straight from the definition (reflected 0xEDB88320, ~init, ~final).
uint32_t ReferenceCrc32(const uint8_t* data, std::size_t size) {
  uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int bit = 0; bit < 8; ++bit)
      c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

TEST(Crc32Test, CheckValue) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
}

TEST(Crc32Test, KnownVectors) {
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("a"), 0xE8B7BE43u);
  EXPECT_EQ(Crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  const std::string zeros(32, '\0');
  EXPECT_EQ(Crc32(zeros), 0x190A55ADu);
}

TEST(Crc32Test, MatchesBitwiseReferenceForAllLengthsAndAlignments) {
  std::mt19937 rng(7);
  std::vector<uint8_t> data(600);
  for (auto& b : data)
    b = static_cast<uint8_t>(rng());
  for (std::size_t start = 0; start < 8; ++start) {
    for (std::size_t size = 0; start + size <= data.size(); size += 1 + size / 16) {
      ASSERT_EQ(Crc32(data.data() + start, size), ReferenceCrc32(data.data() + start, size))
          << "start " << start << " size " << size;
    }
  }
}

TEST(Crc32Test, IncrementalEqualsOneShotAtEverySplit) {
  const std::string text = "MCAP chunk records, split anywhere: the running CRC must not care.";
  const uint32_t whole = Crc32(text);
  for (std::size_t split = 0; split <= text.size(); ++split) {
    const uint32_t first = Crc32Update(0, text.data(), split);
    EXPECT_EQ(Crc32Update(first, text.data() + split, text.size() - split), whole) << split;
  }
}

}  // namespace
}  // namespace liftsim::replay
