// CRC-32 as used by MCAP (IEEE 802.3 / zlib polynomial 0xEDB88320, reflected, init and final
// xor 0xFFFFFFFF). Check value: Crc32("123456789") == 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace liftsim::replay {

// Continues a CRC over more bytes, zlib style: start from 0 and feed the pieces in order, so
// Crc32Update(Crc32Update(0, a), b) == Crc32(a followed by b). The pre/post inversion is inside.
uint32_t Crc32Update(uint32_t crc, const void* data, std::size_t size);

inline uint32_t Crc32Update(uint32_t crc, std::span<const std::byte> data) {
  return Crc32Update(crc, data.data(), data.size());
}

inline uint32_t Crc32(const void* data, std::size_t size) {
  return Crc32Update(0, data, size);
}
inline uint32_t Crc32(std::span<const std::byte> data) {
  return Crc32Update(0, data);
}
inline uint32_t Crc32(std::string_view text) {
  return Crc32Update(0, text.data(), text.size());
}

}  // namespace liftsim::replay
